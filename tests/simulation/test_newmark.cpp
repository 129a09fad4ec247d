// Tests of Newmark integration. Oracles: the closed-form discrete solution of the trapezoidal
// rule for an undamped oscillator (period elongation tan(ω̄h/2) = ωh/2), the exact continuous
// response (lsim with a first-order hold is exact for a piecewise-linear input) with the
// method's second-order convergence, closed-form base motion, and energy decay for γ > 0.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/simulation/newmark.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

Sparse sparse(const Matrix& m) { return m.sparseView(); }

// A chain of three masses and springs (fixed at one end), force on the last mass, outputs: the
// displacement, velocity and acceleration of the last mass. Rayleigh damping 0.2 M + 1e-3 K.
SecondOrderSystem chain() {
  Matrix M = Matrix::Zero(3, 3), K(3, 3);
  M.diagonal() << 2.0, 1.0, 0.5;
  K << 300, -100, 0, -100, 150, -50, 0, -50, 50;
  SecondOrderSystem s;
  s.M = sparse(M);
  s.K = sparse(K);
  s.C = sparse(0.2 * M + 1e-3 * K);
  s.F = Matrix::Zero(3, 1);
  s.F(2, 0) = 1.0;
  const Eigen::RowVector3d last(0, 0, 1);
  s.Cd = Matrix::Zero(3, 3);
  s.Cv = Matrix::Zero(3, 3);
  s.Ca = Matrix::Zero(3, 3);
  s.Cd.row(0) = last;
  s.Cv.row(1) = last;
  s.Ca.row(2) = last;
  s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(3, 1);
  s.input_names = {"f"};
  s.output_names = {"x", "v", "a"};
  return s;
}

// The same chain as a first-order model, states [q; q̇].
StateSpace chain_state_space(const SecondOrderSystem& s) {
  const Matrix M = Matrix(s.M), Minv = M.inverse();
  Matrix A = Matrix::Zero(6, 6), B = Matrix::Zero(6, 1);
  A.topRightCorner(3, 3).setIdentity();
  A.bottomLeftCorner(3, 3) = -Minv * Matrix(s.K);
  A.bottomRightCorner(3, 3) = -Minv * Matrix(s.C);
  B.bottomRows(3) = Minv * s.F;
  Matrix C(3, 6);
  C << s.Cd, s.Cv;
  C += s.Ca * A.bottomRows(3);
  const Matrix D = s.Ca * B.bottomRows(3);
  return StateSpace(A, B, C, D);
}

// An undamped oscillator q̈ + ω² q = 0 with outputs q and q̇/ω (its energy norm is their norm).
SecondOrderSystem oscillator(double w) {
  SecondOrderSystem s;
  s.M = sparse(Matrix::Identity(1, 1));
  s.K = sparse(Matrix::Constant(1, 1, w * w));
  s.C = Sparse(1, 1);
  s.F = Matrix::Zero(1, 1);
  s.Cd = Matrix::Zero(2, 1);
  s.Cv = Matrix::Zero(2, 1);
  s.Ca = Matrix::Zero(2, 1);
  s.Cd(0, 0) = 1.0;
  s.Cv(1, 0) = 1.0 / w;
  s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(2, 1);
  s.input_names = {"u"};
  s.output_names = {"q", "v_over_w"};
  return s;
}

TimeSeries grid_input(double h, double t_end, double (*f)(double)) {
  const auto N = static_cast<Eigen::Index>(std::lround(t_end / h)) + 1;
  Vector t = Vector::LinSpaced(N, 0.0, h * static_cast<double>(N - 1));
  Matrix u(N, 1);
  for (Eigen::Index k = 0; k < N; ++k) u(k, 0) = f(t(k));
  return TimeSeries(t, u, "f");
}

double pulse(double t) { return t < 0.3 ? std::sin(10.0 * t) : 0.2 * std::cos(3.0 * t); }

TEST(Newmark, TrapezoidalRuleOnAnUndampedOscillatorMatchesItsDiscreteClosedForm) {
  // γ = 0: q_k = cos(ω̄ t_k) with tan(ω̄h/2) = ωh/2 (Hughes, The Finite Element Method, 9.3).
  const double w = 20.0, h = 0.01;
  const SecondOrderSystem s = oscillator(w);
  const TimeSeries u = grid_input(h, 5.0, [](double) { return 0.0; });
  Vector q0(1);
  q0 << 1.0;
  const TimeSeries y = newmark(s, u, {.gamma = 0.0, .q0 = q0});
  const double w_bar = 2.0 / h * std::atan(w * h / 2.0);
  for (Eigen::Index k = 0; k < y.samples(); ++k)
    ASSERT_NEAR(y.values()(k, 0), std::cos(w_bar * u.t()(k)), 1e-12) << "sample " << k;
}

TEST(Newmark, ConvergesToTheExactResponseAtSecondOrder) {
  // Reference: lsim with a first-order hold, exact for the piecewise-linear input Newmark sees.
  // The error in displacement, velocity and acceleration must fall by ~4 when h halves (γ = 0).
  const SecondOrderSystem s = chain();
  const StateSpace ss = chain_state_space(s);
  double previous = 0.0;
  for (const double h : {4e-3, 2e-3, 1e-3}) {
    const TimeSeries u = grid_input(h, 1.0, pulse);
    const TimeSeries y = newmark(s, u, {.gamma = 0.0});
    const TimeSeries exact = lsim(ss, u, {.hold = InputHold::foh});
    const double error =
        (y.values() - exact.values()).cwiseAbs().maxCoeff() / exact.values().cwiseAbs().maxCoeff();
    if (previous > 0.0) {
      EXPECT_NEAR(previous / error, 4.0, 0.4) << "h = " << h;
    }
    previous = error;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(Newmark, ThesisGammaStaysCloseToTheExactResponse) {
  // γ = 0.005 adds O(γ h) numerical damping: still within 1% at h = 1e-3 on this chain.
  const SecondOrderSystem s = chain();
  const TimeSeries u = grid_input(1e-3, 1.0, pulse);
  const TimeSeries y = newmark(s, u);
  const TimeSeries exact = lsim(chain_state_space(s), u, {.hold = InputHold::foh});
  EXPECT_LT(
      (y.values() - exact.values()).cwiseAbs().maxCoeff() / exact.values().cwiseAbs().maxCoeff(),
      1e-2);
}

TEST(Newmark, PositiveGammaDampsAnUnresolvedMode) {
  // A mode with ωh = 100 is not resolved. The trapezoidal rule (γ = 0) conserves the energy
  // norm √(q² + (q̇/ω)²) exactly (it is the Cayley transform of the first-order system); γ > 0
  // must make it decay.
  const double w = 1e4, h = 1e-2;
  const SecondOrderSystem s = oscillator(w);
  const TimeSeries u = grid_input(h, 2.0, [](double) { return 0.0; });
  Vector q0(1);
  q0 << 1.0;
  const auto final_energy_norm = [&](double gamma) {
    const TimeSeries y = newmark(s, u, {.gamma = gamma, .q0 = q0});
    return y.values().bottomRows(1).norm();
  };
  EXPECT_NEAR(final_energy_norm(0.0), 1.0, 1e-12);
  EXPECT_LT(final_energy_norm(0.05), 0.5);
}

TEST(Newmark, AbsoluteOutputsAddTheExactBaseMotion) {
  // A massless-coupled base input: F = 0, so the relative motion stays 0 and the outputs are the
  // base motion alone: x_b = a t²/2, v_b = a t, a_b = a for a constant acceleration a.
  SecondOrderSystem s = chain();
  s.F.setZero();
  s.base_displacement << 1, 0, 0;
  s.base_velocity << 0, 1, 0;
  s.base_acceleration << 0, 0, 1;
  const TimeSeries u = grid_input(0.01, 1.0, [](double) { return 2.0; });
  const TimeSeries y = newmark(s, u);
  for (Eigen::Index k = 0; k < y.samples(); ++k) {
    const double t = u.t()(k);
    ASSERT_NEAR(y.values()(k, 0), t * t, 1e-12);
    ASSERT_NEAR(y.values()(k, 1), 2.0 * t, 1e-12);
    ASSERT_NEAR(y.values()(k, 2), 2.0, 1e-12);
  }
}

TEST(Newmark, ReportsProgressUpToOne) {
  const TimeSeries u = grid_input(1e-3, 1.0, pulse);
  double last = 0.0;
  int calls = 0;
  newmark(chain(), u, {.progress = [&](double f) {
            EXPECT_GT(f, last);
            last = f;
            ++calls;
          }});
  EXPECT_DOUBLE_EQ(last, 1.0);
  EXPECT_LE(calls, 102);
}

TEST(Newmark, BadInputsThrowWithTheirNames) {
  const SecondOrderSystem s = chain();
  const TimeSeries u = grid_input(1e-2, 1.0, pulse);
  EXPECT_THROW(newmark(s, u, {.gamma = -0.1}), InvalidArgument);
  EXPECT_THROW(newmark(s, u, {.q0 = Vector::Zero(2)}), InvalidArgument);
  Vector t(3);
  t << 0.0, 0.1, 0.3;
  EXPECT_THROW(newmark(s, TimeSeries(t, Matrix::Zero(3, 1))), InvalidArgument);
  EXPECT_THROW(newmark(s, TimeSeries(t.head(2), Matrix::Zero(2, 2))), InvalidArgument);
  SecondOrderSystem bad = s;
  bad.Cd = Matrix::Zero(3, 2);
  try {
    newmark(bad, u);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("Cd must be 3x3"), std::string::npos) << e.what();
  }
  SecondOrderSystem singular = s;
  singular.M = Sparse(3, 3);
  singular.K = Sparse(3, 3);
  singular.C = Sparse(3, 3);
  EXPECT_THROW(newmark(singular, u), NumericalError);
}

}  // namespace
}  // namespace quell
