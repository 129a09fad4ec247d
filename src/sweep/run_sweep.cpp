// The points of a sweep on a thread pool: run_tasks (quell/base/run_tasks.hpp) starts the
// threads, each takes the next point from a shared counter (dynamic self-scheduling;
// Polychronopoulos & Kuck 1987, "Guided self-scheduling", IEEE Trans. Computers 36(12), with chunks
// of one point).
#include "quell/sweep/run_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>

#include "quell/base/error.hpp"
#include "quell/base/run_tasks.hpp"
#include "quell/study/case_reader.hpp"
#include "quell/study/run_study.hpp"
#include "quell/sweep/case_override.hpp"

namespace quell::sweep {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string case_hash(const SweepCase& sweep_case) {
  constexpr std::uint64_t kOffsetBasis = 14695981039346656037ull;
  constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t hash = kOffsetBasis;
  for (const char c : sweep_case.text) {
    hash ^= std::uint64_t(static_cast<unsigned char>(c));
    hash *= kPrime;
  }
  return fmt::format("{:016x}", hash);
}

study::StudySpec point_spec(const SweepCase& sweep_case, const SweepGrid& grid, Eigen::Index k) {
  require(k >= 0 && k < grid.values.rows(), "point {}: the grid has points 0 to {}", k,
          grid.values.rows() - 1);
  const Eigen::RowVectorXd row = grid.values.row(k);
  const std::vector<double> values(row.data(), row.data() + row.size());
  return study::parse_case(override_fields(sweep_case.text, sweep_case.source, grid.paths, values),
                           sweep_case.source);
}

void check_points(const SweepCase& sweep_case, const SweepGrid& grid) {
  for (Eigen::Index k = 0; k < grid.values.rows(); ++k) (void)point_spec(sweep_case, grid, k);
}

PointRecord run_point(const SweepCase& sweep_case, const SweepGrid& grid, Eigen::Index k) {
  const auto start = std::chrono::steady_clock::now();
  const study::StudySpec spec = point_spec(sweep_case, grid, k);
  PointRecord record;
  try {
    record = record_study(study::run_study(spec));
  } catch (const Error& e) {
    record.error = e.what();
  }
  record.point = k;
  const Eigen::RowVectorXd row = grid.values.row(k);
  record.swept.assign(row.data(), row.data() + row.size());
  record.seconds = seconds_since(start);
  return record;
}

void run_sweep(const SweepCase& sweep_case, const SweepGrid& grid,
               const std::vector<std::int64_t>& points, const SweepOptions& options,
               const std::function<void(PointRecord)>& on_point,
               const std::function<void(const SweepProgress&)>& progress) {
  require(options.threads >= 1, "--threads {}: expected 1 or more", options.threads);
  for (const std::int64_t k : points)
    require(k >= 0 && k < grid.values.rows(), "point {}: the grid has points 0 to {}", k,
            grid.values.rows() - 1);
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  SweepProgress counts{.total = points.size()};
  const int threads = int(std::min<std::size_t>(std::size_t(options.threads), points.size()));
  run_tasks(threads, [&](int) {
    try {
      for (std::size_t i = next++; i < points.size() && !stop; i = next++) {
        PointRecord record = run_point(sweep_case, grid, Eigen::Index(points[i]));
        const std::lock_guard lock(mutex);
        ++counts.done;
        if (!record.error.empty()) ++counts.failed;
        on_point(std::move(record));
        counts.elapsed = seconds_since(start);
        if (progress) progress(counts);
      }
    } catch (...) {
      stop = true;
      throw;
    }
  });
}

}  // namespace quell::sweep
