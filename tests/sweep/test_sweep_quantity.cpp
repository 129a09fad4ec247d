// Tests of a sweep report's quantities and worst points (quell/sweep/sweep_quantity.hpp,
// worst_point.hpp). Oracles: records written by hand with known extremes, 20·log10 of ratios
// chosen as powers of ten (rms_open/rms_closed = 10 is 20 dB exactly), and the order of the CSV
// export for ties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "quell/base/error.hpp"
#include "quell/sweep/sweep_quantity.hpp"
#include "quell/sweep/worst_point.hpp"
#include "thrown_message.hpp"

namespace quell::sweep {
namespace {

using testing::thrown_message;

std::size_t column(std::string_view name) {
  return std::size_t(std::find(kScalarColumns.begin(), kScalarColumns.end(), name) -
                     kScalarColumns.begin());
}

PointRecord record(std::int64_t point, std::vector<double> swept) {
  return {.point = point, .swept = std::move(swept)};
}

TEST(SweepQuantity, RmsReductionIsTwentyLogOfTheRmsRatio) {
  PointRecord r = record(0, {0.0});
  r.scalars[column("rms_open")] = 1e-3;
  r.scalars[column("rms_closed")] = 1e-4;
  const SweepQuantity q = sweep_quantity("rms_reduction_db", {});
  EXPECT_EQ(q.worse, Worse::lower);
  EXPECT_NEAR(*q.value(r), 20.0, 1e-12);
  r.scalars[column("rms_closed")] = 0.0;  // no ratio
  EXPECT_FALSE(q.value(r));
  r.scalars[column("rms_closed")] = std::nullopt;
  EXPECT_FALSE(q.value(r));
}

TEST(SweepQuantity, AnUnstableLoopsRmsIsInfinite) {
  PointRecord r = record(0, {0.0});
  r.scalars[column("rms_open")] = 1e-3;  // rms_closed none: the unstable loop was not simulated
  r.scalars[column("stable_on_full")] = 0.0;
  EXPECT_EQ(*sweep_quantity("rms_closed", {}).value(r), std::numeric_limits<double>::infinity());
  EXPECT_EQ(*sweep_quantity("rms_reduction_db", {}).value(r),
            -std::numeric_limits<double>::infinity());
  r.scalars[column("stable_on_full")] = 1.0;
  EXPECT_FALSE(sweep_quantity("rms_closed", {}).value(r));
}

TEST(SweepQuantity, EffortRatioIsThePeakEffortOverTheLimit) {
  PointRecord r = record(0, {0.0});
  r.scalars[column("peak_effort")] = 3.0;
  const SweepQuantity q = sweep_quantity("effort_ratio", {.effort_limit = 2.0});
  EXPECT_EQ(*q.value(r), 1.5);
  EXPECT_EQ(q.worse, Worse::higher);
  EXPECT_EQ(thrown_message<InvalidArgument>([] { (void)sweep_quantity("effort_ratio", {}); }),
            "effort_ratio: needs the effort limit of the motors (a finite number > 0)");
}

TEST(SweepQuantity, AnUnknownNameIsRefusedWithTheNearest) {
  EXPECT_EQ(thrown_message<InvalidArgument>([] { (void)sweep_quantity("rms_closd", {}); }),
            "rms_closd: not a recorded quantity (did you mean 'rms_closed'?)");
}

TEST(SweepQuantity, EveryRecordedScalarIsAQuantityOfItsColumn) {
  for (std::size_t c = 0; c < kScalarColumns.size(); ++c) {
    const SweepQuantity q = sweep_quantity(kScalarColumns[c], {});
    EXPECT_EQ(q.column, c);
    EXPECT_FALSE(q.label.empty());
  }
  EXPECT_EQ(sweep_quantity("stable_on_full", {}).worse, Worse::lower);
  EXPECT_EQ(sweep_quantity("gamma", {}).worse, Worse::higher);
}

TEST(WorstPoint, IsTheLargestOfAHigherIsWorseQuantityOverThePointsWithAValue) {
  std::vector<PointRecord> records;
  const std::vector<std::optional<double>> gamma{2.0, std::nullopt, 7.5, 3.0,
                                                 std::numeric_limits<double>::quiet_NaN()};
  for (std::size_t k = 0; k < gamma.size(); ++k) {
    records.push_back(record(std::int64_t(k), {double(k), 10.0 * double(k)}));
    records.back().scalars[column("gamma")] = gamma[k];
  }
  const auto worst = worst_point(records, sweep_quantity("gamma", {}));
  ASSERT_TRUE(worst);
  EXPECT_EQ(worst->point, 2);
  EXPECT_EQ(worst->value, 7.5);
  EXPECT_EQ(worst->swept, (std::vector<double>{2.0, 20.0}));
  records[4].scalars[column("gamma")] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(worst_point(records, sweep_quantity("gamma", {}))->point, 4);  // inf is the worst
}

TEST(WorstPoint, IsTheSmallestOfALowerIsWorseQuantityAndTiesGoToTheFirstExported) {
  std::vector<PointRecord> records{record(0, {0.3}), record(1, {0.1}), record(2, {0.2})};
  for (PointRecord& r : records) r.scalars[column("stable_on_full")] = 1.0;
  records[0].scalars[column("stable_on_full")] = 0.0;
  records[2].scalars[column("stable_on_full")] = 0.0;
  const auto worst = worst_point(records, sweep_quantity("stable_on_full", {}));
  ASSERT_TRUE(worst);
  EXPECT_EQ(worst->point, 2);  // swept 0.2 is exported before 0.3
  EXPECT_EQ(worst->value, 0.0);
}

TEST(WorstPoint, NoneWhenNoPointHasAValue) {
  const std::vector<PointRecord> records{record(0, {0.0}), record(1, {1.0})};
  EXPECT_FALSE(worst_point(records, sweep_quantity("gamma", {})));
  EXPECT_FALSE(worst_point({}, sweep_quantity("gamma", {})));
}

}  // namespace
}  // namespace quell::sweep
