crawlerlab_test(learning_tests
  SOURCES fixed_policies_test.cpp determinism_test.cpp q_table_test.cpp plateau_test.cpp architecture_test.cpp trainer_test.cpp policy_set_test.cpp lane_evaluation_test.cpp local_policy_test.cpp vector_loop_test.cpp train_lanes_test.cpp trainer_lanes_test.cpp
  LIBS crawlerlab_learning
  LABELS learning)
target_compile_definitions(learning_tests PRIVATE CRAWLERLAB_LEARNING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

crawlerlab_test(rollout_tests
  SOURCES rollout_test.cpp policy_controller_test.cpp
  LIBS crawlerlab_learning
  LABELS learning)

crawlerlab_test(analyses_tests
  SOURCES robustness_test.cpp visits_test.cpp parallel_test.cpp
  LIBS crawlerlab_learning
  LABELS learning)
