# End-to-end tests of the crawlerlab command line: exit codes, JSON, files.
crawlerlab_test(cli_tests
  SOURCES run_cli.cpp simulate_cli_test.cpp
  LIBS crawlerlab_engine crawlerlab_io nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(cli_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>")
add_dependencies(cli_tests crawlerlab)
