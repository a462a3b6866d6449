# End-to-end tests of `crawlerlab reproduce --quick`: files, plots, the paper's properties that a
# quick run shows, and independence of --jobs.
crawlerlab_test(reproduce_tests
  SOURCES ../cli/run_cli.cpp reproduce_test.cpp
  LIBS crawlerlab_render crawlerlab_engine nlohmann_json::nlohmann_json
  LABELS reproduce)
target_include_directories(reproduce_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_compile_definitions(reproduce_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>")
add_dependencies(reproduce_tests crawlerlab)
