# End-to-end tests of the crawlerlab command line: exit codes, JSON, files. The commands that
# draw are tested in tests/render (cli_test.cpp); without the renderer, that they refuse.
set(CLI_TEST_SOURCES run_cli.cpp simulate_cli_test.cpp train_cli_test.cpp bench_cli_test.cpp)
if(NOT CRAWLERLAB_BUILD_RENDER)
  list(APPEND CLI_TEST_SOURCES no_render_cli_test.cpp)
endif()
crawlerlab_test(cli_tests
  SOURCES ${CLI_TEST_SOURCES}
  LIBS crawlerlab_engine crawlerlab_io nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(cli_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>")
add_dependencies(cli_tests crawlerlab)
