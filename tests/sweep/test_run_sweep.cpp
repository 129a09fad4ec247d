// Tests of the per-point study and the thread pool. Oracles: the study of the case file written
// with the point's value by hand (a second path to the same spec), the modal table's
// frequencies ω/2π, and the serial run against the pool's (the same bytes of the export).
#include <gtest/gtest.h>

#include <algorithm>

#include "quell/base/error.hpp"
#include "quell/base/numbers.hpp"
#include "quell/study/case_reader.hpp"
#include "quell/study/run_study.hpp"
#include "quell/sweep/csv_export.hpp"
#include "quell/sweep/run_sweep.hpp"
#include "quell_test/sweep_case.hpp"
#include "thrown_message.hpp"

namespace quell::sweep {
namespace {

using testing::thrown_message;

std::vector<std::int64_t> every_point(const SweepGrid& grid) {
  std::vector<std::int64_t> points(std::size_t(grid.values.rows()));
  for (std::size_t k = 0; k < points.size(); ++k) points[k] = std::int64_t(k);
  return points;
}

std::string sweep_csv(const SweepGrid& grid, int threads) {
  std::vector<PointRecord> records;
  run_sweep(testing::small_case(), grid, every_point(grid), {.threads = threads},
            [&](PointRecord r) { records.push_back(std::move(r)); });
  return csv_table(grid.paths, records);
}

TEST(RunPoint, IsTheStudyOfTheCaseWrittenWithTheValue) {
  const SweepGrid grid = cartesian_grid({parse_sweep_variable("model.zeta=0.01,0.03")});
  const PointRecord r = run_point(testing::small_case(), grid, 1);
  EXPECT_EQ(r.point, 1);
  EXPECT_EQ(r.swept, (std::vector<double>{0.03}));
  EXPECT_EQ(r.error, "");
  EXPECT_GT(r.seconds, 0.0);
  const PointRecord by_hand = record_study(
      study::run_study(study::parse_case(testing::small_case_text(0.03), "small.yaml")));
  EXPECT_EQ(r.scalars, by_hand.scalars);
  EXPECT_EQ(r.arrays, by_hand.arrays);
  // the cantilever's table: 20 modes, the first at ω = 51.2249939 rad/s; the LQG of the case
  // keeps the full 40-state model stable (examples/cantilever/case.yaml)
  EXPECT_EQ(r.scalars[0], 20.0);
  EXPECT_EQ(r.scalars[1], 40.0);
  ASSERT_EQ(r.arrays[0].size(), 20u);
  EXPECT_DOUBLE_EQ(r.arrays[0][0], 51.2249939 / two_pi);
  EXPECT_EQ(r.scalars[2], 4.0);
  EXPECT_EQ(r.scalars[6], 1.0);
  EXPECT_FALSE(r.arrays[1].empty());
  EXPECT_FALSE(r.scalars[5].has_value());  // γ: not an H∞ design
}

TEST(RunPoint, AFailedStudyIsRecorded) {
  // An order the reader accepts but the 40-state model cannot give: the reduction stage fails.
  const SweepGrid grid = cartesian_grid({parse_sweep_variable("reduction.order=100")});
  const PointRecord r = run_point(testing::small_case(), grid, 0);
  EXPECT_EQ(r.error.rfind("small.yaml: model reduction: ", 0), 0u) << r.error;
  EXPECT_FALSE(r.scalars[0].has_value());
}

TEST(RunPoint, AValueTheReaderRefusesStopsTheSweep) {
  const SweepGrid grid = cartesian_grid({parse_sweep_variable("model.zeta=0.02,-0.5")});
  EXPECT_EQ(thrown_message<FileError>([&] { check_points(testing::small_case(), grid); }),
            "small.yaml:4:9: model.zeta: must be >= 0, found -0.5");
  EXPECT_EQ(
      thrown_message<InvalidArgument>([&] { (void)point_spec(testing::small_case(), grid, 2); }),
      "point 2: the grid has points 0 to 1");
}

TEST(RunSweep, ThreadsGiveTheSameRecords) {
  const SweepGrid grid = cartesian_grid({parse_sweep_variable("model.zeta=0.01:0.01:0.04"),
                                         parse_sweep_variable("controller.r=1,10")});
  EXPECT_EQ(sweep_csv(grid, 3), sweep_csv(grid, 1));
}

TEST(RunSweep, ProgressAndErrors) {
  const SweepGrid grid = cartesian_grid({parse_sweep_variable("model.zeta=0.01,0.02,0.03")});
  std::vector<SweepProgress> seen;
  run_sweep(
      testing::small_case(), grid, {2, 0}, {.threads = 2}, [](PointRecord) {},
      [&](const SweepProgress& p) { seen.push_back(p); });
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1].done, 2u);
  EXPECT_EQ(seen[1].total, 2u);
  EXPECT_EQ(seen[1].failed, 0u);
  EXPECT_EQ(thrown_message<InvalidArgument>([&] {
              run_sweep(testing::small_case(), grid, {0}, {.threads = 0}, [](PointRecord) {});
            }),
            "--threads 0: expected 1 or more");
  EXPECT_EQ(thrown_message<InvalidArgument>([&] {
              run_sweep(testing::small_case(), grid, {3}, {.threads = 1}, [](PointRecord) {});
            }),
            "point 3: the grid has points 0 to 2");
  // what on_point throws stops the sweep and reaches the caller
  EXPECT_EQ(thrown_message<FileError>([&] {
              run_sweep(testing::small_case(), grid, {0, 1, 2}, {.threads = 2},
                        [](PointRecord) { throw FileError("disk full"); });
            }),
            "disk full");
}

TEST(CaseHash, IsFnv1a) {
  // FNV-1a 64 of "" is the offset basis, of "a" 0xaf63dc4c8601ec8c (the FNV reference values).
  EXPECT_EQ(case_hash({.text = ""}), "cbf29ce484222325");
  EXPECT_EQ(case_hash({.text = "a"}), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace quell::sweep
