# store: what runs leave on disk and read back: run folders (store/run_folder.h), their
# configurations as TOML, policy files as JSON, recordings as CSV/NPY. Depends on engine,
# learning and io; the commands and the figures read and write runs only through it.
add_library(crawlerlab_store STATIC
  config_toml.cpp
  folder_kind.cpp
  policy_file.cpp
  recording.cpp
  run_folder.cpp
  run_summary.cpp
  sweep.cpp
  sweep_grid.cpp
)
target_link_libraries(crawlerlab_store PUBLIC crawlerlab_learning crawlerlab_io nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus PRIVATE ZLIB::ZLIB)

# MPI sweeps (store/sweep_mpi.h) in a library of their own, so that only the crawlerlab
# executable links MPI; without it `sweep` still runs with --jobs and --shard.
if(CRAWLERLAB_MPI AND MPI_C_FOUND)
  add_library(crawlerlab_sweep_mpi STATIC sweep_mpi.cpp)
  target_link_libraries(crawlerlab_sweep_mpi PUBLIC crawlerlab_store MPI::MPI_C Threads::Threads)
  # The C API only: mpi.h would otherwise pull in the deprecated C++ bindings and their library.
  target_compile_definitions(crawlerlab_sweep_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
