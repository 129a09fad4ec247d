// A sweep of a case file's study over a grid (docs/sweep.md): the case's YAML with the point's
// values (override_fields), read by the case reader (parse_case) and run (run_study), the result
// recorded (record_study); points on a pool of threads that take the next point when they finish
// one, so slow points do not stall the others. No file is written.
//
//   const quell::sweep::SweepCase c{.text = quell::read_text_file(path), .source = path};
//   quell::sweep::run_sweep(c, grid, all_points(grid), {.threads = 4},
//                           [&](quell::sweep::PointRecord r) { store.write(r); });
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "quell/study/study_spec.hpp"
#include "quell/sweep/point_record.hpp"
#include "quell/sweep/sweep_grid.hpp"

namespace quell::sweep {

// The case file's text and its name (the source name of parse_case: messages, relative paths).
struct SweepCase {
  std::string text;
  std::string source;
};

// 64-bit FNV-1a of the case text (Fowler, Noll, Vo; IETF draft-eastlake-fnv), 16 hex digits:
// the case's identity in a result store and across MPI ranks (not a cryptographic hash).
std::string case_hash(const SweepCase& sweep_case);

// The spec of point k: the case read with the grid's values set — fields in the text, pose
// variables (pose_variables.hpp) into model.pose. Throws InvalidArgument for a path the case does
// not have or that is not a number (override_fields), FileError "SOURCE:LINE:COLUMN: FIELD:
// message" for a value the case reader refuses (parse_case), InvalidArgument for k outside the
// grid.
study::StudySpec point_spec(const SweepCase& sweep_case, const SweepGrid& grid, Eigen::Index k);

// Checks every point's spec (point_spec, and check_pose_variables for its pose) before anything
// runs, so that a bad value stops the sweep with the reader's message at once. Throws as
// point_spec and check_pose_variables, for the first bad point.
void check_points(const SweepCase& sweep_case, const SweepGrid& grid);

// The study at point k recorded: its record_study with point, swept and seconds set and, with
// pose variables, the modes tracked from point 0 (track_point_modes); when the study fails (a
// quell::Error: no stabilizing controller, …) its message in `error`, when the tracking fails
// "mode tracking: " and its message (the study's record kept).
// Throws as point_spec.
PointRecord run_point(const SweepCase& sweep_case, const SweepGrid& grid, Eigen::Index k);

struct SweepProgress {
  std::size_t done = 0;   // points finished in this run
  std::size_t total = 0;  // points of this run
  std::size_t failed = 0;
  double elapsed = 0.0;  // s since the run started
};

struct SweepOptions {
  int threads = 1;  // ≥ 1
};

// Runs the points `points` (rows of the grid) on options.threads threads; `on_point` receives
// each record when its point is finished, `progress` (when set) the counts after it, both called
// by one thread at a time (under a lock: they may write to a store), in the order points finish.
// Throws InvalidArgument for threads < 1 or a point outside the grid, as point_spec, and what
// on_point throws (the other threads stop after their current point; the lowest such exception
// is rethrown, as run_tasks).
void run_sweep(const SweepCase& sweep_case, const SweepGrid& grid,
               const std::vector<std::int64_t>& points, const SweepOptions& options,
               const std::function<void(PointRecord)>& on_point,
               const std::function<void(const SweepProgress&)>& progress = {});

}  // namespace quell::sweep
