# Benchmarks: one object library shared by the crawlerlab_bench program and `crawlerlab bench`.
find_package(benchmark REQUIRED)
add_library(crawlerlab_benchmarks OBJECT
  engine_bench.cpp
  learning_bench.cpp
)
target_link_libraries(crawlerlab_benchmarks PUBLIC crawlerlab_learning benchmark::benchmark)
if(TARGET crawlerlab_render)
  target_sources(crawlerlab_benchmarks PRIVATE render_bench.cpp)
  target_link_libraries(crawlerlab_benchmarks PUBLIC crawlerlab_render)
endif()

add_executable(crawlerlab_bench bench_main.cpp)
target_link_libraries(crawlerlab_bench PRIVATE crawlerlab_benchmarks benchmark::benchmark)
