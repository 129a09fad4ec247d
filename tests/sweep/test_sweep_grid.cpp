// Tests of --over PATH=LIST, the grids and the shards. Oracles: values written out by hand from
// MATLAB's colon rule, the row-major order of nested loops, the C++ standard's fixed 10000th
// output of std::mt19937_64 ([rand.predef]) and the moments of the uniform distribution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "quell/base/error.hpp"
#include "quell/sweep/shard.hpp"
#include "quell/sweep/sweep_grid.hpp"
#include "thrown_message.hpp"

namespace quell::sweep {
namespace {

using testing::thrown_message;

TEST(SweepVariable, RangeFollowsTheColonRule) {
  // 0:0.1:0.3 is 0, 0.1, 0.2, 0.3 in MATLAB: a + k·step, k = 0 … 3 (the last within rounding).
  const SweepVariable v = parse_sweep_variable("model.zeta=0:0.1:0.3");
  EXPECT_EQ(v.path, "model.zeta");
  ASSERT_EQ(v.values.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(v.values[k], double(k) * 0.1);
  EXPECT_TRUE(v.range);
  EXPECT_EQ(v.low, 0.0);
  EXPECT_EQ(v.high, 3 * 0.1);
  // a descending range and one that does not land on b (1:2:6 is 1, 3, 5)
  EXPECT_EQ(parse_sweep_variable("r=3:-1:1").values, (std::vector<double>{3, 2, 1}));
  EXPECT_EQ(parse_sweep_variable("r=1:2:6").values, (std::vector<double>{1, 3, 5}));
  EXPECT_EQ(parse_sweep_variable("r=2:1:2").values, (std::vector<double>{2}));
}

TEST(SweepVariable, ListAndDegrees) {
  const SweepVariable v = parse_sweep_variable("controller.r = 1, 2.5,1e-3");
  EXPECT_EQ(v.path, "controller.r");
  EXPECT_EQ(v.values, (std::vector<double>{1, 2.5, 1e-3}));
  EXPECT_FALSE(v.range);
  EXPECT_EQ(v.low, 1e-3);
  EXPECT_EQ(v.high, 2.5);
  // 0:45:90deg: 0, π/4, π/2 rad
  const SweepVariable d = parse_sweep_variable("q=0:45:90deg");
  ASSERT_EQ(d.values.size(), 3u);
  EXPECT_DOUBLE_EQ(d.values[1], std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(d.values[2], std::numbers::pi / 2);
}

TEST(SweepVariable, BadInputIsNamed) {
  auto message = [](const char* text) {
    return thrown_message<InvalidArgument>([&] { (void)parse_sweep_variable(text); });
  };
  EXPECT_EQ(message("model.zeta"), "--over model.zeta: expected PATH=LIST");
  EXPECT_EQ(message("=1,2"), "--over =1,2: expected PATH=LIST, the PATH is empty");
  EXPECT_EQ(message("a=1,x"), "--over a=1,x: 'x' is not a number");
  EXPECT_EQ(message("a=1,,2"), "--over a=1,,2: '' is not a number");
  EXPECT_EQ(message("a=0:0:1"), "--over a=0:0:1: the step must not be 0");
  EXPECT_EQ(message("a=1:1:0"), "--over a=1:1:0: empty range (0 is below 1 with a step of 1)");
  EXPECT_EQ(message("a=0:1"), "--over a=0:1: a range is a:step:b, got 2 fields");
  EXPECT_EQ(message("a="), "--over a=: the list of values is empty");
  EXPECT_EQ(message("a=0:1e-9:1"),
            "--over a=0:1e-9:1: 1000000001 values, more than the 10000000 allowed");
}

TEST(SweepGrid, CartesianIsRowMajor) {
  const SweepGrid grid =
      cartesian_grid({parse_sweep_variable("a=1,2"), parse_sweep_variable("b=10:10:30")});
  EXPECT_EQ(grid.paths, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(grid.description, "a=1,2 × b=10:10:30");
  Matrix expected(6, 2);
  expected << 1, 10, 1, 20, 1, 30, 2, 10, 2, 20, 2, 30;  // for a: for b: (a, b)
  EXPECT_EQ(grid.values, expected);
  EXPECT_EQ(thrown_message<InvalidArgument>([] {
              (void)cartesian_grid({parse_sweep_variable("a=1"), parse_sweep_variable("a=2")});
            }),
            "--over a=2: a is swept twice");
  EXPECT_EQ(thrown_message<InvalidArgument>([] { (void)cartesian_grid({}); }),
            "a sweep needs at least one --over PATH=LIST");
}

TEST(SweepGrid, MonteCarloIsSeededAndUniform) {
  // The generator: the standard fixes the 10000th output of a default-seeded mt19937_64.
  std::mt19937_64 reference;
  reference.discard(9999);
  EXPECT_EQ(reference(), 9981545732273789042ull);

  constexpr std::size_t kSamples = 20000;
  const std::vector<SweepVariable> variables{parse_sweep_variable("x=2:0.5:4"),
                                             parse_sweep_variable("k=1,2,3")};
  const SweepGrid grid = monte_carlo_grid(variables, kSamples, 7);
  ASSERT_EQ(grid.values.rows(), Eigen::Index(kSamples));
  EXPECT_EQ(grid.description, "monte carlo 20000 points, seed 7: x=2:0.5:4, k=1,2,3");
  // x uniform on [2, 4]: mean 3, σ of the mean (2/√12)/√N ≈ 0.004; within 5σ.
  const double tolerance_mean = 5 * (2 / std::sqrt(12.0)) / std::sqrt(double(kSamples));
  EXPECT_NEAR(grid.values.col(0).mean(), 3.0, tolerance_mean);
  EXPECT_GE(grid.values.col(0).minCoeff(), 2.0);
  EXPECT_LT(grid.values.col(0).maxCoeff(), 4.0);
  // k one of its values, each with probability 1/3 (σ of a share √(p(1−p)/N) ≈ 0.0033; 5σ)
  const double tolerance_share = 5 * std::sqrt((1.0 / 3) * (2.0 / 3) / double(kSamples));
  for (const double value : {1.0, 2.0, 3.0}) {
    const double share = (grid.values.col(1).array() == value).cast<double>().mean();
    EXPECT_NEAR(share, 1.0 / 3, tolerance_share) << value;
  }
  // the same seed gives the same points, another seed others
  EXPECT_EQ(monte_carlo_grid(variables, 50, 7).values, grid.values.topRows(50));
  EXPECT_NE(monte_carlo_grid(variables, 50, 8).values, grid.values.topRows(50));
  EXPECT_EQ(thrown_message<InvalidArgument>([&] { (void)monte_carlo_grid(variables, 0, 7); }),
            "--samples 0: expected 1 to 10000000 random points");
}

TEST(Shard, RoundRobinPartitionsThePoints) {
  const Shard shard = parse_shard("1/3");
  EXPECT_EQ(shard.index, 1);
  EXPECT_EQ(shard.count, 3);
  EXPECT_EQ(shard_text(shard), "1/3");
  EXPECT_EQ(shard_points(shard, 8), (std::vector<std::int64_t>{1, 4, 7}));
  // the shards of 0/N … N−1/N together hold every point once
  std::multiset<std::int64_t> all;
  for (std::int64_t i = 0; i < 4; ++i)
    for (const std::int64_t k : shard_points({.index = i, .count = 4}, 11)) all.insert(k);
  EXPECT_EQ(all.size(), 11u);
  EXPECT_EQ(std::set<std::int64_t>(all.begin(), all.end()).size(), 11u);
  for (const char* bad : {"3/3", "-1/2", "1", "a/b", "0/0", "1/2x"})
    EXPECT_EQ(thrown_message<InvalidArgument>([&] { (void)parse_shard(bad); }),
              fmt::format("--shard {}: expected i/N with 0 <= i < N (whole numbers)", bad));
}

}  // namespace
}  // namespace quell::sweep
