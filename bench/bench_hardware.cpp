// Placeholder: Google Benchmarks.
#include <benchmark/benchmark.h>
