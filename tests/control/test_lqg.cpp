// Tests of quell::lqg, lqg_regulator and close_loop: the separation principle (closed-loop poles
// = eig(A − BK) ∪ eig(A − LC), a second computation of the same spectrum) with and without a
// feedthrough D (an acceleration measurement), and the argument checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/control/lqg.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// Eigenvalues of the 2n-state closed loop agree with those of the two n-state problems to the
// conditioning of lightly damped pairs (ζ ≥ 0.01 here): 1e-8 relative to max|λ|.
constexpr double kSpectrumTolerance = 1e-8;

// The largest distance from an element of `a` to its nearest neighbour in `b`, and back:
// a comparison of spectra independent of the order the eigen-solver returns them in.
double spectrum_distance(const ComplexVector& a, const ComplexVector& b) {
  const auto one_way = [](const ComplexVector& from, const ComplexVector& to) {
    double worst = 0.0;
    for (const Complex& x : from) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Complex& y : to) nearest = std::min(nearest, std::abs(x - y));
      worst = std::max(worst, nearest);
    }
    return worst;
  };
  return std::max(one_way(a, b), one_way(b, a));
}

ComplexVector joined(const ComplexVector& a, const ComplexVector& b) {
  ComplexVector all(a.size() + b.size());
  all << a, b;
  return all;
}

LqgWeights weights_for(const StateSpace& plant) {
  const Eigen::Index n = plant.nx(), m = plant.nu(), p = plant.ny();
  return {.Q = plant.C().transpose() * plant.C() * 100.0 + Matrix::Identity(n, n) * 1e-3,
          .R = Matrix::Identity(m, m),
          .Qn = Matrix::Identity(m, m) * 10.0,
          .Rn = Matrix::Identity(p, p) * 0.01};
}

// Oracle: separation principle on a seeded 2-input 2-output modal plant.
TEST(Lqg, ClosedLoopPolesAreRegulatorAndObserverPoles) {
  const StateSpace plant = testing::random_modal_model(6, 0.01, 1.0, 100.0, 2, 2, 21);
  const LqgDesign design = lqg(plant, weights_for(plant));
  EXPECT_EQ(design.controller.nx(), plant.nx());
  EXPECT_EQ(design.controller.input_names(), plant.output_names());
  const ComplexVector expected = joined(design.regulator.poles, design.estimator.poles);
  EXPECT_LE(spectrum_distance(design.closed_loop_poles, expected),
            kSpectrumTolerance * expected.cwiseAbs().maxCoeff());
}

// Oracle: separation principle again with D ≠ 0 (the measured output is an acceleration), where
// the controller carries the L D K term; and with close_loop assembled by hand on the full
// plant.
TEST(Lqg, AccelerationMeasurementWithFeedthrough) {
  const StateSpace modal = testing::random_modal_model(5, 0.02, 2.0, 80.0, 1, 1, 4);
  // y = q̈ = C (−ω² q − 2ζω q̇ + b u) for position rows C: y = C A x + C B u.
  const StateSpace plant(modal.A(), modal.B(), modal.C() * modal.A(), modal.C() * modal.B());
  ASSERT_GT(plant.D().norm(), 0.0);
  const LqgDesign design = lqg(plant, weights_for(plant));
  const ClosedLoop loop = close_loop(plant, design.controller, {0}, {0});
  EXPECT_TRUE(loop.stable);
  const ComplexVector expected = joined(design.regulator.poles, design.estimator.poles);
  EXPECT_LE(spectrum_distance(loop.poles, expected),
            kSpectrumTolerance * expected.cwiseAbs().maxCoeff());
}

// Oracle: a discrete plant: the predictor-form controller gives |λ| < 1 and the separation.
TEST(Lqg, DiscretePlant) {
  const StateSpace plant((Matrix(2, 2) << 1.0, 0.1, 0.0, 1.0).finished(),
                         (Matrix(2, 1) << 0.005, 0.1).finished(),
                         (Matrix(1, 2) << 1.0, 0.0).finished(), Matrix::Zero(1, 1), 0.1);
  const LqgDesign design = lqg(plant, weights_for(plant));
  const ComplexVector expected = joined(design.regulator.poles, design.estimator.poles);
  EXPECT_LE(spectrum_distance(design.closed_loop_poles, expected), kSpectrumTolerance);
  EXPECT_LT(expected.cwiseAbs().maxCoeff(), 1.0);
}

TEST(Lqg, SizesAreChecked) {
  const StateSpace plant = testing::random_modal_model(2, 0.01, 1.0, 10.0, 1, 1, 2);
  EXPECT_THAT([&] { (void)lqg_regulator(plant, Matrix::Zero(1, 3), Matrix::Zero(4, 1)); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("K must be 1x4")));
  const LqgDesign design = lqg(plant, weights_for(plant));
  EXPECT_THAT([&] { (void)close_loop(plant, design.controller, {0}, {}); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("0 measured outputs given, the controller has 1 inputs")));
}

}  // namespace
}  // namespace quell
