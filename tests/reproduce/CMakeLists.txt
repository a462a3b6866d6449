# End-to-end tests of `crawlerlab reproduce --quick`: files, plots, the paper's properties that a
# quick run shows, and independence of --jobs.
crawlerlab_test(reproduce_tests
  SOURCES ../cli/run_cli.cpp reproduce_test.cpp ${PROJECT_SOURCE_DIR}/ui/reproduce/points.cpp
  LIBS crawlerlab_render crawlerlab_engine nlohmann_json::nlohmann_json
  LABELS reproduce)
target_include_directories(reproduce_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_compile_definitions(reproduce_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>")
add_dependencies(reproduce_tests crawlerlab)

# The figures' pure computations, compiled from ui/reproduce without GL or the CLI.
crawlerlab_test(figure_data_tests
  SOURCES figure_data_test.cpp
          ${PROJECT_SOURCE_DIR}/ui/reproduce/appendix_data.cpp ${PROJECT_SOURCE_DIR}/ui/reproduce/fig2_data.cpp
          ${PROJECT_SOURCE_DIR}/ui/reproduce/fig3_data.cpp ${PROJECT_SOURCE_DIR}/ui/reproduce/fig4_data.cpp
          ${PROJECT_SOURCE_DIR}/ui/reproduce/ensemble.cpp ${PROJECT_SOURCE_DIR}/ui/reproduce/points.cpp
          ${PROJECT_SOURCE_DIR}/ui/reproduce/fig5_data.cpp ${PROJECT_SOURCE_DIR}/ui/reproduce/fig6_data.cpp
  LIBS crawlerlab_learning
  LABELS reproduce)
