# store: what runs leave on disk and read back: run folders (store/run_folder.h), their
# configurations as TOML, policy files as JSON (and --policy arguments: store/policy_arg.h),
# recordings as CSV/NPY, sweep folders (store/sweep.h). Depends on engine, learning and io;
# the commands and the figures read and write runs only through it.
add_library(crawlerlab_store STATIC
  config_toml.cpp
  folder_kind.cpp
  policy_arg.cpp
  policy_file.cpp
  recording.cpp
  run_folder.cpp
  run_lanes.cpp
  run_naming.cpp
  run_summary.cpp
  sweep.cpp
  sweep_grid.cpp
)
target_link_libraries(crawlerlab_store PUBLIC crawlerlab_learning crawlerlab_io nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus PRIVATE ZLIB::ZLIB)
