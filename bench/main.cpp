// Google Benchmark entry point for every bench/*.cpp.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
