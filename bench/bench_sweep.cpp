// Google Benchmark of the sweep module (docs/sweep.md): points per second of a small sweep (the
// cantilever case of quell_test/sweep_case.hpp, 8 points) on 1 and 2 threads, and the result
// store's overhead per point — one transaction in SQLite's write-ahead log, synchronous NORMAL
// (quell/sweep/result_store.hpp), on the file system of the temporary directory — against the
// point's study time.
// Run with QUELL_SOURCE_DIR set or from the repository root (quell_test/example_paths.hpp).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "quell/sweep/result_store.hpp"
#include "quell/sweep/run_sweep.hpp"
#include "quell_test/sweep_case.hpp"
#include "quell_test/temp_dir.hpp"

namespace {

using namespace quell::sweep;

SweepGrid bench_grid() {
  return cartesian_grid({parse_sweep_variable("model.zeta=0.01:0.01:0.04"),
                         parse_sweep_variable("controller.r=1,10")});
}

std::vector<std::int64_t> all_rows(const SweepGrid& grid) {
  std::vector<std::int64_t> points(std::size_t(grid.values.rows()));
  for (std::size_t k = 0; k < points.size(); ++k) points[k] = std::int64_t(k);
  return points;
}

// The 8 points of the grid on state.range(0) threads, records kept in memory.
void BM_SweepPoints(benchmark::State& state) {
  const SweepCase sweep_case = quell::testing::small_case();
  const SweepGrid grid = bench_grid();
  const std::vector<std::int64_t> points = all_rows(grid);
  for (auto _ : state) {
    std::size_t records = 0;
    run_sweep(sweep_case, grid, points, {.threads = int(state.range(0))},
              [&](PointRecord) { ++records; });
    benchmark::DoNotOptimize(records);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(points.size()));
}
BENCHMARK(BM_SweepPoints)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One point's record written to a store (one transaction), the record of the case's study.
void BM_StoreWritePoint(benchmark::State& state) {
  const SweepGrid grid = bench_grid();
  const PointRecord record = run_point(quell::testing::small_case(), grid, 0);
  const quell::testing::TempDir dir;
  ResultStore store = ResultStore::create(
      dir / "bench.db",
      {.case_hash = "0", .grid = grid.description, .variables = grid.paths, .points = 1 << 30});
  std::int64_t point = 0;
  for (auto _ : state) {
    PointRecord r = record;
    r.point = point++;
    store.write(r);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StoreWritePoint)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
