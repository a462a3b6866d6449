crawlerlab_test(learning_tests
  SOURCES fixed_policies_test.cpp determinism_test.cpp
  LIBS crawlerlab_learning
  LABELS learning)
