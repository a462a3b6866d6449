# crawlerlab sweep: the grid parser (pure), the progress line, and sweeps run through the binary four ways
# (--jobs 1, --jobs 2, mpirun, two shards and merge), killed and resumed, and on Slurm.
crawlerlab_test(sweep_grid_tests
  SOURCES sweep_grid_test.cpp
  LIBS crawlerlab_store
  LABELS sweep)
crawlerlab_test(sweep_progress_tests
  SOURCES sweep_progress_test.cpp
  LIBS crawlerlab_runner
  LABELS sweep)
crawlerlab_test(sweep_cli_tests
  SOURCES sweep_cli_test.cpp ../cli/run_cli.cpp
  LIBS crawlerlab_store crawlerlab_io nlohmann_json::nlohmann_json
  LABELS "sweep;cli")
target_compile_definitions(sweep_cli_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>"
                           CRAWLERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CRAWLERLAB_SWEEP_MPI=$<BOOL:$<TARGET_EXISTS:crawlerlab_sweep_mpi>>)
add_dependencies(sweep_cli_tests crawlerlab)
