crawlerlab_test(store_tests
  SOURCES config_toml_test.cpp policy_file_test.cpp run_folder_test.cpp run_lifecycle_test.cpp run_lanes_test.cpp
  LIBS crawlerlab_store ZLIB::ZLIB
  LABELS store)
