# learning: controllers (fixed and learned policies), Q-learning architectures, training
# protocol, evaluation and analyses. Depends on engine only.
add_library(crawlerlab_learning STATIC
  evaluation.cpp
  fixed_policies.cpp
  local_policy.cpp
  robustness.cpp
  visits.cpp
)
target_link_libraries(crawlerlab_learning PUBLIC crawlerlab_engine)
