// Gain scheduling over several variables (issue 21): the rectangular grid, its multilinear
// interpolation, and a schedule over q2 × q3 of the 2L2JM with a third link
// (examples/three_link). Oracles: a bilinear
// function, which bilinear interpolation reproduces exactly (Numerical Recipes 3rd ed. §3.6), and
// the weights of the cell's corners by hand; a scalar schedule interpolated by hand; the point
// designs of lqg at the grid points (the schedule must be them exactly); the poles of every
// frozen closed loop at and between the grid points.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/control/lqg.hpp"
#include "quell/fem/structure.hpp"
#include "quell/schedule/aligned_modal_plants.hpp"
#include "quell/schedule/frozen_disk_margins.hpp"
#include "quell/schedule/frozen_pose_stability.hpp"
#include "quell/schedule/grid_interpolation.hpp"
#include "quell/schedule/schedule_lqg.hpp"
#include "quell/schedule/scheduled_controller.hpp"
#include "three_link_schedule.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using testing::matrices_near;
using testing::ThreeLink;
using testing::thrown_message;

constexpr double kGridDegree = std::numbers::pi / 180.0;
constexpr double kGridRounding = 1e-14;

Matrix one_by_one(double v) { return Matrix::Constant(1, 1, v); }

// x ∈ {0, 1, 3}, y ∈ {0, 2}: points numbered ix·2 + iy.
const ScheduleGrid kGrid{{"x", "y"}, {{0.0, 1.0, 3.0}, {0.0, 2.0}}};

TEST(ScheduleGrid, NumbersItsPointsRowMajorAndRefinesEveryDirection) {
  EXPECT_EQ(grid_points(kGrid), 6u);
  EXPECT_EQ(grid_point(kGrid, 3), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(grid_point(kGrid, 4), (std::vector<double>{3.0, 0.0}));
  const ScheduleGrid refined = refined_grid(kGrid, 1);
  EXPECT_EQ(refined.values[0], (std::vector<double>{0.0, 0.5, 1.0, 2.0, 3.0}));
  EXPECT_EQ(refined.values[1], (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_TRUE(is_grid_point(kGrid, {1.0, 2.0}));
  EXPECT_FALSE(is_grid_point(kGrid, {1.0, 1.0}));
  EXPECT_EQ(thrown_message<InvalidArgument>([] {
              check_grid({{"x", "x"}, {{0.0}, {1.0}}});
            }),
            "schedule x × x: the variable x is named twice");
}

TEST(MultilinearWeights, AreTheCornersOfTheCellByHand) {
  // (2, 0.5): t = 1/2 in [1, 3], t = 1/4 in [0, 2]
  const std::vector<GridWeight> w = multilinear_weights(kGrid, {2.0, 0.5});
  ASSERT_EQ(w.size(), 4u);
  const std::vector<std::pair<std::size_t, double>> expected{
      {2, 0.5 * 0.75}, {3, 0.5 * 0.25}, {4, 0.5 * 0.75}, {5, 0.5 * 0.25}};
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(w[c].point, expected[c].first);
    EXPECT_NEAR(w[c].weight, expected[c].second, kGridRounding);
  }
  // on an edge (x a grid value): two corners; at a grid point: that point alone, weight 1
  const std::vector<GridWeight> edge = multilinear_weights(kGrid, {1.0, 1.0});
  ASSERT_EQ(edge.size(), 2u);
  EXPECT_EQ(edge[0].point, 2u);
  EXPECT_EQ(edge[1].point, 3u);
  const std::vector<GridWeight> at = multilinear_weights(kGrid, {3.0, 2.0});
  ASSERT_EQ(at.size(), 1u);
  EXPECT_EQ(at[0].point, 5u);
  EXPECT_EQ(at[0].weight, 1.0);
  EXPECT_EQ(thrown_message<InvalidArgument>([] {
              (void)multilinear_weights(kGrid, {2.0, 2.5});
            }),
            "schedule y: y = 2.5 is outside the grid [0, 2]");
}

TEST(MultilinearWeights, ReproduceABilinearFunctionExactly) {
  // f(x, y) = 1 + 2x − 3y + xy/2 is bilinear: its bilinear interpolation is f itself
  const auto f = [](double x, double y) { return 1.0 + 2.0 * x - 3.0 * y + 0.5 * x * y; };
  std::vector<Matrix> tabulated;
  for (std::size_t p = 0; p < grid_points(kGrid); ++p) {
    const std::vector<double> v = grid_point(kGrid, p);
    tabulated.push_back(one_by_one(f(v[0], v[1])));
  }
  for (const auto& [x, y] : {std::pair{2.0, 0.5}, std::pair{0.3, 1.7}, std::pair{3.0, 0.25}})
    EXPECT_NEAR(interpolate(tabulated, multilinear_weights(kGrid, {x, y}))(0, 0), f(x, y), 1e-13)
        << x << ", " << y;
}

TEST(ScheduledController, InterpolatesBilinearlyOverTwoVariables) {
  // x' = a x + u, y = x with a = −1, −2, −3, −5 at (0,0), (0,1), (1,0), (1,1); K = L = 1. At
  // (1/2, 1/2) a = (−1 − 2 − 3 − 5)/4 = −2.75, the observer's A = a − K − L = −4.75; at (1, 1)
  // −7.
  ScheduledController c{
      .grid = {{"s", "t"}, {{0.0, 1.0}, {0.0, 1.0}}}, .plants = {}, .K = {}, .L = {}};
  for (const double a : {-1.0, -2.0, -3.0, -5.0}) {
    c.plants.emplace_back(one_by_one(a), one_by_one(1), one_by_one(1));
    c.K.push_back(one_by_one(1));
    c.L.push_back(one_by_one(1));
  }
  EXPECT_NEAR(scheduled_controller_at(c, {0.5, 0.5}).A()(0, 0), -4.75, kGridRounding);
  EXPECT_EQ(scheduled_controller_at(c, {1.0, 1.0}).A()(0, 0), -7.0);
  EXPECT_THAT(thrown_message<InvalidArgument>([&] { (void)scheduled_controller_at(c, 0.5); }),
              ::testing::HasSubstr("one value given for 2 scheduling variables"));
}

TEST(FrozenDiskMargins, AreTheDiskMarginsOfTheLoopsAtTheGridPointsByHand) {
  // x' = a x + u, y = x; K = k, L = l: the controller −k l/(s − a + k + l), so the loop broken at
  // the input is L(s) = k l / ((s − a + k + l)(s − a)), and its disk margin (σ = 0) is
  // α = 1 / max_ω |(1 − L)/(2(1 + L))| (Seiler, Packard & Gahinet 2020, eq. 9), here on a dense
  // frequency grid.
  const std::vector<double> a{-1.0, -3.0}, k{2.0, 4.0}, l{1.0, 3.0};
  ScheduledController c{.grid = {{"theta"}, {{0.0, 1.0}}}, .plants = {}, .K = {}, .L = {}};
  for (std::size_t i = 0; i < 2; ++i) {
    c.plants.emplace_back(one_by_one(a[i]), one_by_one(1), one_by_one(1));
    c.K.push_back(one_by_one(k[i]));
    c.L.push_back(one_by_one(l[i]));
  }
  const std::vector<FrozenMargin> m = frozen_disk_margins(
      c, [&](const std::vector<double>& q) { return c.plants[q[0] == 0.0 ? 0 : 1]; });
  ASSERT_EQ(m.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    double worst = 0.0;
    for (int j = 0; j <= 200000; ++j) {
      const std::complex<double> s(0.0, std::pow(10.0, -3.0 + 6.0 * j / 200000.0));
      const std::complex<double> loop = k[i] * l[i] / ((s - a[i] + k[i] + l[i]) * (s - a[i]));
      worst = std::max(worst, std::abs((1.0 - loop) / (2.0 * (1.0 + loop))));
    }
    EXPECT_EQ(m[i].values, (std::vector<double>{double(i)}));
    EXPECT_NEAR(m[i].input.alpha, 1.0 / worst, 1e-3 / worst) << i;
  }
}

TEST(ScheduleOverTwoVariables, AtAGridPointIsThePointDesign) {
  const ThreeLink arm;
  const ScheduledController c = arm.schedule();
  ASSERT_EQ(c.plants.size(), 6u);
  for (std::size_t i = 0; i < c.plants.size(); ++i) {
    const StateSpace& p = c.plants[i];
    EXPECT_EQ(p.nx(), 2 * ThreeLink::kModes);
    const QuadraticWeights q =
        output_weights(p, Vector::Constant(4, 1e4).asDiagonal(), Matrix::Identity(3, 3));
    const LqgDesign point = lqg(p, {.Q = q.Q,
                                    .R = q.R,
                                    .N = q.N,
                                    .G = p.B(),
                                    .Qn = Matrix::Identity(3, 3),
                                    .Rn = 1e-6 * Matrix::Identity(4, 4),
                                    .Nn = {}});
    const StateSpace k = scheduled_controller_at(c, grid_point(c.grid, i));
    EXPECT_TRUE(matrices_near(k.A(), point.controller.A(), 0.0)) << i;
    EXPECT_TRUE(matrices_near(k.B(), point.controller.B(), 0.0)) << i;
    EXPECT_TRUE(matrices_near(k.C(), point.controller.C(), 0.0)) << i;
  }
}

TEST(ScheduleOverTwoVariables, RefusesAGridWhoseLinesDisagreeOnAMode) {
  // At 30° steps each line of the spanning tree pairs its modes (MAC ≥ 0.5 along it), but mode 5
  // reached from (0, 30°) along q2 is not mode 5 reached along q3 from (30°, 0): MAC 0.36.
  ThreeLink arm;
  arm.grid.values = {{0.0, 30 * kGridDegree, 60 * kGridDegree}, {0.0, 30 * kGridDegree}};
  EXPECT_THAT(thrown_message<NumericalError>([&] { (void)arm.schedule(); }),
              ::testing::HasSubstr("mode 5 at q2=0 deg,q3=30 deg and at q2=30 deg,q3=30 deg"));
}

TEST(ScheduleOverTwoVariables, KeepsTheFrozenLoopsStableBetweenItsPointsInEveryDirection) {
  const ThreeLink arm;
  const ScheduledController c = arm.schedule();
  const FrozenStability s = frozen_pose_stability(
      c, [&](const std::vector<double>& q) { return arm.plant_at(q); }, 2);
  ASSERT_EQ(s.loops.size(), 7u * 4u);  // (2 intervals × 3 + 1) × (1 interval × 3 + 1)
  std::size_t grid_loops = 0;
  for (const FrozenLoop& loop : s.loops) {
    grid_loops += loop.grid_point ? 1 : 0;
    EXPECT_TRUE(loop.stable) << "q2 = " << loop.values[0] / kGridDegree
                             << " deg, q3 = " << loop.values[1] / kGridDegree << " deg, max Re "
                             << loop.worst_pole_margin;
  }
  EXPECT_EQ(grid_loops, 6u);
  EXPECT_TRUE(s.stable);
}

}  // namespace
}  // namespace quell
