// The SB10YD magnitude fit against the functions whose magnitude it is given: a first-order
// lead d(s) = 10 (s + 1)/(s + 10) and a second-order one (both stable and minimum phase, so the
// fit of their order can reproduce them), a constant for order 0; the fit's poles and zeros in
// the open left half-plane; every bad input's message.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/linalg/minimum_phase_fit.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

// SB10YD interpolates log|d| linearly onto 2048 points of the unit circle (after a bilinear map)
// before its cepstrum: the fit of the exact order reproduces the magnitude to about the
// interpolation error of the grid (measured: at most 3.9e-3 relative, on 60 and 80 points over
// five and four decades).
constexpr double kMagnitudeTolerance = 1e-2;
constexpr double kConstantTolerance = 1e-6;  // order 0: the cepstrum of a constant

Vector logspace(double a, double b, Eigen::Index n) {
  return Vector::LinSpaced(n, std::log10(a), std::log10(b)).unaryExpr([](double x) {
    return std::pow(10.0, x);
  });
}

double fit_magnitude(const MinimumPhaseFit& fit, double w) {
  const Eigen::Index n = fit.A.rows();
  if (n == 0) return std::abs(fit.D);
  const ComplexMatrix sI_A =
      Complex(0.0, w) * ComplexMatrix::Identity(n, n) - fit.A.cast<Complex>();
  const Complex value =
      fit.C.cast<Complex>().dot(sI_A.partialPivLu().solve(fit.B.cast<Complex>())) + fit.D;
  return std::abs(value);
}

void expect_stable_minimum_phase(const MinimumPhaseFit& fit) {
  if (fit.A.rows() == 0) return;
  const ComplexVector poles = Eigen::EigenSolver<Matrix>(fit.A).eigenvalues();
  const ComplexVector zeros =
      Eigen::EigenSolver<Matrix>(fit.A - fit.B * fit.C.transpose() / fit.D).eigenvalues();
  for (const Complex& p : poles) EXPECT_LT(p.real(), 0.0) << p;
  for (const Complex& z : zeros) EXPECT_LT(z.real(), 0.0) << z;
}

// The fit of the data's own order: that order, the magnitude reproduced, stable, minimum phase.
void expect_reproduced(const Vector& w, const Vector& magnitude, int order) {
  const MinimumPhaseFit fit = fit_minimum_phase(w, magnitude, order);
  ASSERT_EQ(fit.A.rows(), order);
  for (Eigen::Index k = 0; k < w.size(); ++k)
    EXPECT_NEAR(fit_magnitude(fit, w(k)) / magnitude(k), 1.0, kMagnitudeTolerance) << w(k);
  expect_stable_minimum_phase(fit);
}

TEST(MinimumPhaseFit, FirstOrderLeadIsReproduced) {
  const Vector w = logspace(1e-2, 1e3, 60);
  const Vector magnitude =
      w.unaryExpr([](double x) { return 10.0 * std::abs(Complex(1.0, x) / Complex(10.0, x)); });
  expect_reproduced(w, magnitude, 1);
}

TEST(MinimumPhaseFit, SecondOrderIsReproduced) {
  // d(s) = (s² + 2s + 4)/(s² + 0.5s + 1): a lightly damped pair of poles and zeros.
  const Vector w = logspace(1e-2, 1e2, 80);
  const Vector magnitude = w.unaryExpr([](double x) {
    const Complex s(0.0, x);
    return std::abs((s * s + 2.0 * s + 4.0) / (s * s + 0.5 * s + 1.0));
  });
  expect_reproduced(w, magnitude, 2);
}

TEST(MinimumPhaseFit, OrderZeroOfAConstantIsTheConstant) {
  const Vector w = logspace(0.1, 10.0, 20);
  const MinimumPhaseFit fit = fit_minimum_phase(w, Vector::Constant(20, 3.0), 0);
  EXPECT_EQ(fit.A.rows(), 0);
  EXPECT_NEAR(std::abs(fit.D), 3.0, 3.0 * kConstantTolerance);
}

TEST(MinimumPhaseFit, BadInputIsOneClearMessage) {
  const Vector w = logspace(0.1, 10.0, 5), m = Vector::Ones(5);
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { fit_minimum_phase(w, m, -1); }),
            "fit_minimum_phase: order is -1 (expected ≥ 0)");
  EXPECT_EQ(
      testing::thrown_message<InvalidArgument>([&] { fit_minimum_phase(w, Vector::Ones(4), 1); }),
      "fit_minimum_phase: 5 frequencies but 4 magnitudes (expected one per frequency)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { fit_minimum_phase(w, m, 5); }),
            "fit_minimum_phase: 5 frequencies for order 5 (expected at least 6)");
  Vector bad = m;
  bad(2) = 0.0;
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { fit_minimum_phase(w, bad, 1); }),
            "fit_minimum_phase: magnitude[2] = 0 (expected finite and > 0)");
  Vector descending = w;
  descending(3) = 0.5;
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { fit_minimum_phase(descending, m, 1); }),
            "fit_minimum_phase: w[3] = 0.5 (expected finite, ≥ 0 and ascending)");
}

}  // namespace
}  // namespace quell
