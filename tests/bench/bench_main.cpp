// crawlerlab_bench: the project's benchmarks as a plain Google Benchmark program.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
