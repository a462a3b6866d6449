crawlerlab_test(engine_tests
  SOURCES crawler_test.cpp
  LIBS crawlerlab_engine
  LABELS engine)
