crawlerlab_test(io_tests
  SOURCES files_test.cpp csv_test.cpp peak_memory_test.cpp file_lock_test.cpp
  LIBS crawlerlab_io
  LABELS io)
