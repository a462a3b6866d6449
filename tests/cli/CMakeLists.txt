# End-to-end tests of the crawlerlab command line: exit codes, JSON, files. The commands that
# draw are tested in tests/render (cli_test.cpp); without the renderer, that they refuse.
set(CLI_TEST_SOURCES run_cli.cpp simulate_cli_test.cpp train_cli_test.cpp bench_cli_test.cpp)
if(NOT CRAWLERLAB_BUILD_RENDER)
  list(APPEND CLI_TEST_SOURCES no_render_cli_test.cpp)
endif()
crawlerlab_test(cli_tests
  SOURCES ${CLI_TEST_SOURCES}
  LIBS crawlerlab_engine crawlerlab_io nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(cli_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>")
add_dependencies(cli_tests crawlerlab)

# The bad-input catalogue (data/bad_inputs.tsv), what failed or signalled commands leave, and
# the refusal of a video spec whose runs are missing: rows and tests of the commands that draw
# are skipped in a build without the renderer.
crawlerlab_test(bad_input_tests
  SOURCES bad_input_catalogue_test.cpp nothing_left_test.cpp video_runs_test.cpp run_cli.cpp
  LIBS crawlerlab_io
  LABELS cli)
target_compile_definitions(bad_input_tests PRIVATE
  CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>"
  CRAWLERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CRAWLERLAB_BAD_INPUTS_TSV="${CMAKE_CURRENT_SOURCE_DIR}/data/bad_inputs.tsv"
  CRAWLERLAB_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/bad_inputs")
add_dependencies(bad_input_tests crawlerlab)
# Test discovery lists one test a row: a changed table rebuilds the test, which lists its rows again.
set_source_files_properties(bad_input_catalogue_test.cpp PROPERTIES
  OBJECT_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_inputs.tsv")

# Out of disk space half-way (a 2 MB tmpfs; skipped where mounting is not allowed): a failed
# command leaves nothing it made. The commands that draw are covered where the build has them.
crawlerlab_test(full_disk_tests
  SOURCES full_disk_test.cpp run_cli.cpp
  LIBS crawlerlab_io
  LABELS cli)
target_compile_definitions(full_disk_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>")
add_dependencies(full_disk_tests crawlerlab)

# SIGKILL at several points of train, video and reproduce --quick: complete files or none, and
# the next run ends with the bytes of an uninterrupted one. Video and reproduce need the
# renderer (and read PNG and MP4 back with it).
set(KILL_TEST_LIBS crawlerlab_io nlohmann_json::nlohmann_json)
if(CRAWLERLAB_BUILD_RENDER)
  list(APPEND KILL_TEST_LIBS crawlerlab_render PkgConfig::LIBAV)
endif()
crawlerlab_test(kill_tests
  SERIAL
  SOURCES kill_test.cpp compare_outputs.cpp run_cli.cpp
  LIBS ${KILL_TEST_LIBS}
  LABELS cli)
target_compile_definitions(kill_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>")
target_include_directories(kill_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
add_dependencies(kill_tests crawlerlab)
if(CRAWLERLAB_BUILD_RENDER)
  target_compile_definitions(bad_input_tests PRIVATE CRAWLERLAB_TEST_WITH_RENDER=1)
  target_compile_definitions(kill_tests PRIVATE CRAWLERLAB_TEST_WITH_RENDER=1)
  target_compile_definitions(full_disk_tests PRIVATE CRAWLERLAB_TEST_WITH_RENDER=1)
endif()

# reproduce trains as a sweep: one go, two shards then --merge, and mpirun -np 2 give the same
# files (the MPI case where the build has MPI and mpirun is found).
if(CRAWLERLAB_BUILD_RENDER)
  crawlerlab_test(reproduce_shard_tests
    SOURCES reproduce_shard_test.cpp compare_outputs.cpp run_cli.cpp
    LIBS crawlerlab_io nlohmann_json::nlohmann_json
    LABELS cli)
  target_compile_definitions(reproduce_shard_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>"
                             CRAWLERLAB_TEST_MPI=$<BOOL:$<TARGET_EXISTS:crawlerlab_sweep_mpi>>)
  add_dependencies(reproduce_shard_tests crawlerlab)
endif()

# Two writers of one folder at once, and the folders sweep refuses (the run lifecycle).
crawlerlab_test(run_lock_tests
  SOURCES run_lock_test.cpp run_cli.cpp
  LIBS crawlerlab_io nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(run_lock_tests PRIVATE CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>")
