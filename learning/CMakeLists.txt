# learning: controllers (fixed and learned policies), Q-learning architectures, training
# protocol, evaluation and analyses. Depends on engine only.
add_library(crawlerlab_learning STATIC
  architecture.cpp
  evaluation.cpp
  exploring_controller.cpp
  fixed_policies.cpp
  greedy_policy.cpp
  lane_evaluation.cpp
  local_policy.cpp
  plateau.cpp
  policy_controller.cpp
  policy_set.cpp
  q_learner.cpp
  q_learner_lanes.cpp
  q_learner_lanes_centres.cpp
  q_table.cpp
  redundancy.cpp
  robustness.cpp
  rollout.cpp
  train_params.cpp
  trainer.cpp
  trainer_lanes.cpp
  visits.cpp
)
# The AVX-512 training loops (CRAWLERLAB_SIMD; q_learner.cpp runs the scalar loop without them).
if(CRAWLERLAB_SIMD)
  target_sources(crawlerlab_learning PRIVATE q_learner_avx512.cpp q_learner_hive_avx512.cpp q_learner_lanes_avx512.cpp)
endif()
target_link_libraries(crawlerlab_learning PUBLIC crawlerlab_engine crawlerlab_io)
