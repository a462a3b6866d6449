crawlerlab_test(engine_tests
  SOURCES cpg_test.cpp crawler_test.cpp variants_test.cpp periodic_test.cpp failures_test.cpp theory_test.cpp crawler_lanes_test.cpp vector_step_test.cpp
  LIBS crawlerlab_engine
  LABELS engine)

# A build without the SIMD kernels holds no AVX-512 instruction: the program runs on any CPU of
# its target (objdump finds no zmm register in it).
find_program(CRAWLERLAB_OBJDUMP objdump)
if(NOT CRAWLERLAB_SIMD AND CRAWLERLAB_OBJDUMP)
  add_test(NAME NoAvx512InstructionsWithoutSimd
    COMMAND bash -c "set -o pipefail; '${CRAWLERLAB_OBJDUMP}' -d \"$1\" | { ! grep -m1 zmm; }" _ $<TARGET_FILE:crawlerlab>)
  set_tests_properties(NoAvx512InstructionsWithoutSimd PROPERTIES LABELS engine)
endif()
