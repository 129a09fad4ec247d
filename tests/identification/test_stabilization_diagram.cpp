// Stabilization diagram. Oracle: three modes with known ω, ζ and shapes (three_modes.hpp): over
// orders 2..20 the selected modes are they, noise-free to 1e-6 and with 1 % output noise within
// the tolerances below, and the poles that fit the noise are not selected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/identification/stabilization_diagram.hpp"
#include "three_modes.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void expect_selected(const StabilizationDiagram& diagram, const testing::ThreeModes& three,
                     double frequency_tol, double damping_tol, double shape_tol) {
  ASSERT_EQ(diagram.selected.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    const IdentifiedMode& mode = diagram.selected[std::size_t(i)].mode;
    const double f = three.frequency_hz[std::size_t(i)], zeta = three.damping[std::size_t(i)];
    EXPECT_NEAR(mode.frequency_hz, f, frequency_tol * f);
    EXPECT_NEAR(mode.damping, zeta, damping_tol * zeta);
    EXPECT_LT((mode.shape - three.normalized_shape(i).cast<Complex>()).norm(), shape_tol);
  }
}

// The record with seeded white noise of `level` times each output's RMS added.
Matrix with_noise(Matrix y, double level) {
  std::mt19937 rng(23);
  std::normal_distribution<double> normal;
  for (Eigen::Index j = 0; j < y.cols(); ++j) {
    const double rms = std::sqrt(y.col(j).squaredNorm() / double(y.rows()));
    for (Eigen::Index k = 0; k < y.rows(); ++k) y(k, j) += level * rms * normal(rng);
  }
  return y;
}

// Noise-free records leave the orders above the true one without information (their singular
// values are rounding: SLICOT fits it, poles beyond Nyquist), so the "noise-free" record carries
// a noise floor of 1e-6 of the outputs' RMS (1e-9 is not enough: no mode is selected).
TEST(StabilizationDiagram, SelectsTheThreeModesOfNearlyNoiseFreeRecords) {
  const testing::ThreeModes three;
  Matrix u;
  const Matrix y = with_noise(three.record(4000, u).y, 1e-6);
  const StabilizationDiagram diagram = stabilization_diagram(u, y, three.Ts, 2, 20);
  ASSERT_EQ(diagram.orders.size(), 19u);
  EXPECT_EQ(diagram.orders.front().order, 2);
  for (const StabilizationPole& pole : diagram.orders.front().poles) EXPECT_FALSE(pole.stable());
  constexpr double kNoiseFreeTol = 1e-6;  // issue 22
  expect_selected(diagram, three, kNoiseFreeTol, kNoiseFreeTol, kNoiseFreeTol);
  for (const SelectedMode& mode : diagram.selected) EXPECT_GT(mode.stable_orders, 9);
}

TEST(StabilizationDiagram, SelectsTheThreeModesAndNoNoisePoleWithOnePercentNoise) {
  const testing::ThreeModes three;
  Matrix u;
  const Matrix y = with_noise(three.record(20000, u).y, 0.01);
  const StabilizationDiagram diagram = stabilization_diagram(u, y, three.Ts, 2, 20);
  // 1 % output noise over 20000 samples: the frequencies to 0.1 %, the damping ratios (the
  // ratios of small numbers) to 5 %, the shapes to 1 % (measured: frequencies 3.5e-5 relative,
  // damping 4.6e-3 relative, at worst, the 13 Hz mode).
  constexpr double kFrequencyTol = 1e-3, kDampingTol = 0.05, kShapeTol = 0.01;
  expect_selected(diagram, three, kFrequencyTol, kDampingTol, kShapeTol);
}

// Oracle: the exact impulse response of the three modes (h_k = C A^{k−1} B of the sampled model,
// 400 samples: 2 s, the 3 Hz mode decays to 47 %): over orders 2..20 ERA selects the three modes
// to 1e-8 (issue 22: noise-free), each stable at every order from the true one (6) on, and from
// that order on every stable pole is one of them (the rounding-level singular values beyond the
// sixth give no pole that persists; below it the truncated realizations are near, not exact).
TEST(StabilizationDiagram, EraOfANoiseFreeImpulseResponseSelectsTheThreeModes) {
  const testing::ThreeModes three;
  const StabilizationDiagram diagram =
      era_stabilization_diagram(testing::markov_parameters_of(three.model, 400), three.Ts, 2, 20);
  ASSERT_EQ(diagram.orders.size(), 19u);
  EXPECT_EQ(diagram.block_rows, 199);
  constexpr double kNoiseFreeTol = 1e-8;
  expect_selected(diagram, three, kNoiseFreeTol, kNoiseFreeTol, kNoiseFreeTol);
  for (const SelectedMode& mode : diagram.selected) EXPECT_GE(mode.stable_orders, 14);
  for (const StabilizationOrder& order : diagram.orders)
    for (const StabilizationPole& pole : order.poles) {
      if (order.order < 6 || !pole.stable()) continue;
      const auto& f = three.frequency_hz;
      EXPECT_TRUE(std::any_of(f.begin(), f.end(),
                              [&](double true_hz) {
                                return std::abs(pole.mode.frequency_hz - true_hz) <=
                                       kNoiseFreeTol * true_hz;
                              }))
          << "order " << order.order << ": " << pole.mode.frequency_hz << " Hz";
    }
}

// Oracle: the contract in stabilization_diagram.hpp.
TEST(StabilizationDiagram, BadInputNamesWhatIsWrong) {
  const testing::ThreeModes three;
  Matrix u;
  const Matrix y = three.record(200, u).y;
  EXPECT_THAT(
      [&] { stabilization_diagram(u, y, three.Ts, 5, 5); },
      ThrowsMessage<InvalidArgument>(HasSubstr("expected orders 1 <= min < max, got 5..5")));
  EXPECT_THAT(
      [&] { stabilization_diagram(u, y, three.Ts, 2, 10, {}, {.mac = 1.5}); },
      ThrowsMessage<InvalidArgument>(HasSubstr("criterion mac must be in (0, 1], got 1.5")));
  EXPECT_THAT([&] { stabilization_diagram(u, y, three.Ts, 2, 30); },
              ThrowsMessage<InvalidArgument>(HasSubstr("order 30 is larger than the data allow")));
  const std::vector<Matrix> markov = testing::markov_parameters_of(three.model, 10);
  EXPECT_THAT(
      [&] { era_stabilization_diagram(markov, three.Ts, 4, 3); },
      ThrowsMessage<InvalidArgument>(HasSubstr("expected orders 1 <= min < max, got 4..3")));
  EXPECT_THAT([&] { era_stabilization_diagram(markov, three.Ts, 2, 30); },
              ThrowsMessage<InvalidArgument>(HasSubstr(
                  "era: order 30 requested, but the Hankel matrix has 5 nonzero singular values")));
}

}  // namespace
}  // namespace quell
