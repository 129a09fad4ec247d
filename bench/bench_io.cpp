// Benchmarks of quell's time series files: a 10⁶ × 4 series (t and the three inputs of the
// lsim case of bench/compare_octave.sh, sin(2π j t), dt = 1e-4 s) written and read as CSV
// (17 significant digits, ~79 MB), .npy (32 MB) and .mat (uncompressed, 32 MB), through the
// page cache of the system's temporary directory (a TempDir of the io tests).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "quell/io/time_series_file.hpp"
#include "quell_test/temp_dir.hpp"

namespace {

using quell::Matrix;
using quell::TimeSeries;
using quell::Vector;

constexpr double kTs = 1e-4;

TimeSeries sine_series(Eigen::Index samples) {
  const Vector t = Vector::LinSpaced(samples, 0.0, kTs * static_cast<double>(samples - 1));
  Matrix u(samples, 3);
  for (Eigen::Index j = 0; j < 3; ++j)
    u.col(j) = (2.0 * std::numbers::pi * static_cast<double>(j + 1) * t).array().sin();
  return TimeSeries(t, u);
}

void write_series(benchmark::State& state, const std::string& extension) {
  const TimeSeries series = sine_series(state.range(0));
  const quell::testing::TempDir dir;
  const auto file = dir / ("s" + extension);
  for (auto _ : state) quell::write_time_series(file, series);
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(file)));
}

void read_series(benchmark::State& state, const std::string& extension) {
  const quell::testing::TempDir dir;
  const auto file = dir / ("s" + extension);
  quell::write_time_series(file, sine_series(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(quell::read_time_series(file).values().data());
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(file)));
}

void BM_write_csv(benchmark::State& state) { write_series(state, ".csv"); }
void BM_read_csv(benchmark::State& state) { read_series(state, ".csv"); }
void BM_write_npy(benchmark::State& state) { write_series(state, ".npy"); }
void BM_read_npy(benchmark::State& state) { read_series(state, ".npy"); }
void BM_write_mat(benchmark::State& state) { write_series(state, ".mat"); }
void BM_read_mat(benchmark::State& state) { read_series(state, ".mat"); }

BENCHMARK(BM_write_csv)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read_csv)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_npy)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read_npy)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_mat)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read_mat)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
