# engine: crawler physics. std + Eigen only.
add_library(crawlerlab_engine STATIC
  cpg.cpp
  crawler.cpp
  crawler_lanes.cpp
  failures.cpp
  params.cpp
  recorder.cpp
  theory.cpp
  theory_check.cpp
)
# The AVX-512 step of one crawler (CRAWLERLAB_SIMD; crawler.cpp has the scalar fallback).
if(CRAWLERLAB_SIMD)
  target_sources(crawlerlab_engine PRIVATE crawler_simd.cpp)
endif()
target_include_directories(crawlerlab_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_engine PUBLIC Eigen3::Eigen)
