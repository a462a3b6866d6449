crawlerlab_test(engine_tests
  SOURCES cpg_test.cpp crawler_test.cpp variants_test.cpp periodic_test.cpp failures_test.cpp theory_test.cpp crawler_lanes_test.cpp vector_step_test.cpp
  LIBS crawlerlab_engine
  LABELS engine)
