# engine: crawler physics. std + Eigen only.
add_library(crawlerlab_engine STATIC
  cpg.cpp
  crawler.cpp
  crawler_lanes.cpp
  crawler_simd.cpp
  failures.cpp
  params.cpp
  recorder.cpp
  theory.cpp
  theory_check.cpp
)
target_include_directories(crawlerlab_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_engine PUBLIC Eigen3::Eigen)
