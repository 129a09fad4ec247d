// The main() of the Google Benchmark binaries: the process settings of quell's own programs
// (quell::keep_freed_memory, as apps/quell/main.cpp), then Google Benchmark's usual main.
#include <benchmark/benchmark.h>

#include "quell/base/heap.hpp"

int main(int argc, char** argv) {
  quell::keep_freed_memory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
