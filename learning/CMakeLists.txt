# learning: controllers (fixed and learned policies), Q-learning architectures, training
# protocol, evaluation and analyses. Depends on engine only.
add_library(crawlerlab_learning STATIC
  architecture.cpp
  evaluation.cpp
  fixed_policies.cpp
  greedy_policy.cpp
  lane_evaluation.cpp
  local_policy.cpp
  plateau.cpp
  policy_controller.cpp
  policy_set.cpp
  q_learner.cpp
  q_learner_avx512.cpp
  q_learner_hive_avx512.cpp
  q_table.cpp
  redundancy.cpp
  robustness.cpp
  rollout.cpp
  train_params.cpp
  trainer.cpp
  visits.cpp
)
target_link_libraries(crawlerlab_learning PUBLIC crawlerlab_engine crawlerlab_io)
