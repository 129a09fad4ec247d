// The points of a sweep on a thread pool: run_tasks (quell/base/run_tasks.hpp) starts the
// threads, each takes the next point from a shared counter (dynamic self-scheduling;
// Polychronopoulos & Kuck 1987, "Guided self-scheduling", IEEE Trans. Computers 36(12), with chunks
// of one point).
#include "quell/sweep/run_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iterator>
#include <mutex>

#include "quell/base/error.hpp"
#include "quell/base/run_tasks.hpp"
#include "quell/study/case_reader.hpp"
#include "quell/study/run_study.hpp"
#include "quell/sweep/case_override.hpp"
#include "quell/sweep/pose_tracking.hpp"
#include "quell/sweep/pose_variables.hpp"

namespace quell::sweep {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The tracked modes into the record's arrays after frequencies_hz and hsv (kArrayColumns).
void record_tracking(PointModeTracking tracking, PointRecord& record) {
  record.arrays[2] = std::move(tracking.frequencies_hz);
  record.arrays[3] = std::move(tracking.order);
  record.arrays[4] = std::move(tracking.mac);
  record.tracked_kinds = std::move(tracking.kinds);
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
  std::vector<std::string> fields, joints;
  std::vector<double> field_values, joint_values;
  for (std::size_t j = 0; j < grid.paths.size(); ++j) {
    const bool joint = is_pose_variable(grid.paths[j]);
    (joint ? joints : fields).push_back(grid.paths[j]);
    (joint ? joint_values : field_values).push_back(grid.values(k, Eigen::Index(j)));
  }
  study::StudySpec spec = study::parse_case(
      override_fields(sweep_case.text, sweep_case.source, fields, field_values), sweep_case.source);
  if (!joints.empty()) spec.model.pose = pose_with_values(spec.model.pose, joints, joint_values);
  return spec;
}

void check_points(const SweepCase& sweep_case, const SweepGrid& grid) {
  std::vector<std::string> joints;
  std::copy_if(grid.paths.begin(), grid.paths.end(), std::back_inserter(joints), is_pose_variable);
  for (Eigen::Index k = 0; k < grid.values.rows(); ++k)
    check_pose_variables(point_spec(sweep_case, grid, k).model, joints, sweep_case.source);
}

PointRecord run_point(const SweepCase& sweep_case, const SweepGrid& grid, Eigen::Index k) {
  const auto start = std::chrono::steady_clock::now();
  const study::StudySpec spec = point_spec(sweep_case, grid, k);
  PointRecord record;
  try {
    const study::StudyResult result = study::run_study(spec);
    record = record_study(result);
    if (std::any_of(grid.paths.begin(), grid.paths.end(), is_pose_variable))
      record_tracking(track_point_modes(point_spec(sweep_case, grid, 0).model, spec.model,
                                        result.model.modes.modes()),
                      record);
  } catch (const Error& e) {
    // a failed tracking keeps the study's record (its arrays stay empty)
    record.error = fmt::format("{}{}", record.scalars[0] ? "mode tracking: " : "", e.what());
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
