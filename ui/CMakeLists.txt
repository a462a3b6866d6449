# ui: the crawlerlab executable (CLI commands and the ImGui lab). It composes library pieces;
# no physics and no learning maths here.

add_library(crawlerlab_cli STATIC
  cli.cpp
  config.cpp
  policy_arg.cpp
)
target_link_libraries(crawlerlab_cli PUBLIC crawlerlab_learning CLI11::CLI11 nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus)

add_executable(crawlerlab
  main.cpp
  cmd_bench.cpp
  cmd_simulate.cpp
)
target_link_libraries(crawlerlab PRIVATE crawlerlab_cli crawlerlab_benchmarks benchmark::benchmark Threads::Threads)
