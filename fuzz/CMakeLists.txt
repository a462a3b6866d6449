# libFuzzer targets, one per parser of CrawlerLab's input files (CRAWLERLAB_FUZZ, clang only).
# scripts/fuzz.sh builds the `fuzzers` target and runs each fuzz_NAME on fuzz/corpus/NAME.
add_custom_target(fuzzers)

# crawlerlab_fuzzer(NAME SOURCES... LIBS libs...): the libFuzzer executable fuzz_NAME.
function(crawlerlab_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers fuzz_${name})
endfunction()

crawlerlab_fuzzer(config_toml    SOURCES config_toml_fuzz.cpp    LIBS crawlerlab_store)
crawlerlab_fuzzer(video_spec     SOURCES video_spec_fuzz.cpp     LIBS crawlerlab_playback)
crawlerlab_fuzzer(policy_json    SOURCES policy_json_fuzz.cpp    LIBS crawlerlab_store)
crawlerlab_fuzzer(npy            SOURCES npy_fuzz.cpp            LIBS crawlerlab_io)
crawlerlab_fuzzer(csv_line       SOURCES csv_line_fuzz.cpp       LIBS crawlerlab_io)
crawlerlab_fuzzer(learning_curve SOURCES learning_curve_fuzz.cpp run_folder_fixture.cpp LIBS crawlerlab_store)
crawlerlab_fuzzer(policies       SOURCES policies_fuzz.cpp       run_folder_fixture.cpp LIBS crawlerlab_store)
crawlerlab_fuzzer(checkpoint     SOURCES checkpoint_fuzz.cpp     run_folder_fixture.cpp LIBS crawlerlab_store)
crawlerlab_fuzzer(sweep_grid     SOURCES sweep_grid_fuzz.cpp     LIBS crawlerlab_store)
