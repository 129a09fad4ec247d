// Tests of lsim against closed-form responses and against a second route (c2d, then lsim).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <numbers>
#include <random>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/sampled_hold.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using testing::matrices_near;
using ::testing::ThrowsMessage;

// The hold is exact for its class of inputs, so only rounding remains: ~1e-16 per step, grown
// over 2·10⁴ steps and by the condition of e^{Ah} for the lightly damped mode.
constexpr double kExactHoldTol = 1e-9;

// G(s) = ω²/(s² + 2ζωs + ω²) with x = [q; q'], y = ω² q.
StateSpace second_order(double w, double zeta) {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -w * w, -2 * zeta * w;
  B << 0, 1;
  C << w * w, 0;
  return StateSpace(A, B, C);
}

// max_k |y_k − y_exact,k| / max_k |y_exact,k|.
double relative_error(const Vector& y, const Vector& exact) {
  return (y - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
}

Vector grid(Eigen::Index N, double h) { return Vector::LinSpaced(N, 0.0, h * double(N - 1)); }

// A seeded modal model: mode k at ω = w_step·(k + 1), ζ = zeta, m inputs on the velocities and p
// outputs on the positions with normal entries (outputs scaled by ω when `scale_outputs`).
StateSpace random_modal(Eigen::Index modes, Eigen::Index m, Eigen::Index p, double w_step,
                        double zeta, bool scale_outputs, std::mt19937& rng) {
  const Eigen::Index n = 2 * modes;
  std::normal_distribution<double> normal;
  Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, m), C = Matrix::Zero(p, n);
  for (Eigen::Index k = 0; k < modes; ++k) {
    const double w = w_step * double(k + 1);
    A.block<2, 2>(2 * k, 2 * k) << 0, 1, -w * w, -2 * zeta * w;
    for (Eigen::Index j = 0; j < m; ++j) B(2 * k + 1, j) = normal(rng);
    for (Eigen::Index i = 0; i < p; ++i) C(i, 2 * k) = (scale_outputs ? w : 1.0) * normal(rng);
  }
  return StateSpace(A, B, C);
}

class SecondOrder : public ::testing::TestWithParam<double> {
 protected:
  const double w = 2 * std::numbers::pi * 5, zeta = GetParam();
  const double sigma = zeta * w, wd = w * std::sqrt(1 - zeta * zeta);
  const StateSpace sys = second_order(w, zeta);
  const Vector t = grid(20001, 1e-4);
};

// Oracle: the closed-form step response 1 − e^{−σt}(cos ω_d t + (σ/ω_d) sin ω_d t).
TEST_P(SecondOrder, ZohStepIsTheAnalyticStepResponse) {
  const Vector exact = (1.0 - (-sigma * t.array()).exp() *
                                  ((wd * t.array()).cos() + sigma / wd * (wd * t.array()).sin()))
                           .matrix();
  const SimulationResult by_lsim = lsim(sys, Matrix::Ones(t.size(), 1), t);
  EXPECT_LT(relative_error(by_lsim.y.col(0), exact), kExactHoldTol);
  EXPECT_LT(relative_error(step(sys, t)[0].y.col(0), exact), kExactHoldTol);
}

// Oracle: the closed-form impulse response (ω²/ω_d) e^{−σt} sin ω_d t.
TEST_P(SecondOrder, ImpulseIsTheAnalyticImpulseResponse) {
  const Vector exact = (w * w / wd * (-sigma * t.array()).exp() * (wd * t.array()).sin()).matrix();
  EXPECT_LT(relative_error(impulse(sys, t)[0].y.col(0), exact), kExactHoldTol);
}

// Oracle: the closed-form ramp response, from the partial fractions
// ω²/(s²(s² + 2ζωs + ω²)) = 1/s² − (2ζ/ω)/s + ((2ζ/ω)s + 4ζ² − 1)/(s² + 2ζωs + ω²):
// y = t − 2ζ/ω + e^{−σt}((2ζ/ω) cos ω_d t + ((2ζ² − 1)/ω_d) sin ω_d t). The first-order hold is
// exact for this piecewise-linear input; the zero-order hold is not (a check that the test bites).
TEST_P(SecondOrder, FohIsExactForARamp) {
  const Eigen::ArrayXd s = t.array();
  const Vector exact = (s - 2 * zeta / w +
                        (-sigma * s).exp() * (2 * zeta / w * (wd * s).cos() +
                                              (2 * zeta * zeta - 1) / wd * (wd * s).sin()))
                           .matrix();
  EXPECT_LT(relative_error(lsim(sys, t, t, {.hold = InputHold::foh, .x0 = {}}).y.col(0), exact),
            kExactHoldTol);
  EXPECT_GT(relative_error(lsim(sys, t, t).y.col(0), exact), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Damping, SecondOrder, ::testing::Values(0.02, 5e-5));

// The thesis's hard case: a modal model with a rigid mode and modes from 2π·5 to 5·10⁴ rad/s,
// ζ = 5e-5, one output per mode (y_i = ω_i² q_i, y = q for the rigid mode).
// Oracle: each mode's closed-form step response, 1 − e^{−σt}(cos ω_d t + (σ/ω_d) sin ω_d t), and
// t²/2 for the rigid mode, each output checked relative to its own peak.
TEST(Lsim, ModalModelWithARigidModeAndFastModesIsExactForAStep) {
  const double zeta = 5e-5;
  const std::vector<double> omegas{0.0, 2 * std::numbers::pi * 5, 2 * std::numbers::pi * 500, 5e4};
  const Eigen::Index modes = std::ssize(omegas), n = 2 * modes;
  Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, 1), C = Matrix::Zero(modes, n);
  for (Eigen::Index i = 0; i < modes; ++i) {
    const double w = omegas[static_cast<std::size_t>(i)];
    A(2 * i, 2 * i + 1) = 1;
    A(2 * i + 1, 2 * i) = -w * w;
    A(2 * i + 1, 2 * i + 1) = -2 * zeta * w;
    B(2 * i + 1, 0) = 1;
    C(i, 2 * i) = w > 0 ? w * w : 1.0;
  }
  const Vector t = grid(20001, 1e-5);
  const Matrix y = step(StateSpace(A, B, C), t)[0].y;
  for (Eigen::Index i = 0; i < modes; ++i) {
    const double w = omegas[static_cast<std::size_t>(i)];
    const double sigma = zeta * w, wd = w * std::sqrt(1 - zeta * zeta);
    const Eigen::ArrayXd s = t.array();
    const Vector exact =
        w > 0 ? Vector(1.0 - (-sigma * s).exp() * ((wd * s).cos() + sigma / wd * (wd * s).sin()))
              : Vector(s * s / 2);
    EXPECT_LT(relative_error(y.col(i), exact), kExactHoldTol) << "mode " << i << ", ω = " << w;
  }
}

// A seeded random continuous model and input.
StateSpace random_model(std::mt19937& rng, Eigen::Index n, Eigen::Index m, Eigen::Index p) {
  std::normal_distribution<double> normal;
  const auto random = [&](Eigen::Index r, Eigen::Index c) {
    return Matrix(Matrix::NullaryExpr(r, c, [&] { return normal(rng); }));
  };
  // Shift A's spectrum left of −0.5 so the model is stable.
  Matrix A = random(n, n);
  A -= (A.eigenvalues().real().maxCoeff() + 0.5) * Matrix::Identity(n, n);
  return StateSpace(A, random(n, m), random(p, n), random(p, m));
}

// Oracle: a second route to the same samples — lsim of the c2d model (MATLAB's definition of
// lsim for a continuous model), for both holds; the states agree too for the zero-order hold.
TEST(Lsim, ContinuousAgreesWithTheC2dModel) {
  std::mt19937 rng(42);
  const StateSpace sys = random_model(rng, 6, 2, 3);
  const Vector t = grid(500, 0.01);
  const Matrix u =
      Matrix::NullaryExpr(t.size(), 2, [&] { return std::normal_distribution<>()(rng); });
  const Vector x0 = Vector::LinSpaced(6, -1, 1);
  constexpr double kSameRecurrenceTol = 1e-12;  // the same products, ordered differently
  const SimulationResult zoh = lsim(sys, u, t, {.x0 = x0, .keep_states = true});
  const SimulationResult zoh_d = lsim(c2d(sys, 0.01), u, t, {.x0 = x0, .keep_states = true});
  EXPECT_TRUE(matrices_near(zoh.y, zoh_d.y, kSameRecurrenceTol));
  EXPECT_TRUE(matrices_near(zoh.x, zoh_d.x, kSameRecurrenceTol));
  // With foh the c2d model's state is ξ = x − Λu: start both from x0 = 0 and u[0] = 0.
  Matrix u0 = u;
  u0.row(0).setZero();
  const SimulationResult foh = lsim(sys, u0, t, {.hold = InputHold::foh, .x0 = {}});
  const SimulationResult foh_d = lsim(c2d(sys, 0.01, {.method = Discretization::foh}), u0, t);
  EXPECT_TRUE(matrices_near(foh.y, foh_d.y, kSameRecurrenceTol));
}

// Oracle: the dense path. A modal model (30 modes [0 1; −ω² −2ζω], ω from 1 to 30 rad/s, 3
// inputs, 2 outputs), whose Φ lsim steps block by block, against the same transfer function in
// a seeded orthogonal basis Q, whose Φ is dense: y agrees, and the states map back
// (x_modal = x_dense Qᵀ row by row), for both holds, over a length that is not a multiple of
// lsim's blocks of samples.
TEST(Lsim, ModalBlocksAgreeWithTheDensePathForBothHolds) {
  const Eigen::Index n = 60;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const StateSpace modal = random_modal(n / 2, 3, 2, 1.0, 0.02, true, rng);
  const Matrix &A = modal.A(), &B = modal.B(), &C = modal.C();
  const Matrix Q = Eigen::HouseholderQR<Matrix>(Matrix::NullaryExpr(n, n, [&] {
                     return normal(rng);
                   })).householderQ();
  const StateSpace dense(Q.transpose() * A * Q, Q.transpose() * B, C * Q);
  const Vector t = grid(2500, 1e-3);
  Matrix u(t.size(), 3);
  for (Eigen::Index j = 0; j < 3; ++j)
    u.col(j) = (2 * std::numbers::pi * double(j + 1) * t.array()).sin();
  // The two routes round differently: ~1e-16 per operation, grown over 2500 steps and by the
  // ω² = 900 spread of the blocks' entries, which the dense basis mixes.
  constexpr double kBasisTol = 1e-10;
  for (const InputHold hold : {InputHold::zoh, InputHold::foh}) {
    const SimulationResult by_blocks = lsim(modal, u, t, {.hold = hold, .keep_states = true});
    const SimulationResult by_dense = lsim(dense, u, t, {.hold = hold, .keep_states = true});
    EXPECT_TRUE(matrices_near(by_blocks.y, by_dense.y, kBasisTol));
    EXPECT_TRUE(matrices_near(by_blocks.x, Matrix(by_dense.x * Q.transpose()), kBasisTol));
  }
}

// Oracle: closed-form free responses of each block of a block-diagonal model whose states are
// interleaved (so the propagator must permute): a real pole e^{−t}, a damped rotation
// e^{−σt}[cos ωt  sin ωt; −sin ωt  cos ωt] and a 3×3 Jordan block e^{−2t}[1 t t²/2; 0 1 t; 0 0 1].
TEST(Lsim, KeepsTheStatesOfABlockDiagonalModelInTheirOriginalOrder) {
  const double sigma = 0.3, w = 7.0;
  // Original state order: jordan0, rot0, real, jordan1, rot1, jordan2.
  Matrix A = Matrix::Zero(6, 6);
  A(2, 2) = -1;
  A(1, 1) = A(4, 4) = -sigma;
  A(1, 4) = w;
  A(4, 1) = -w;
  A(0, 0) = A(3, 3) = A(5, 5) = -2;
  A(0, 3) = A(3, 5) = 1;
  const StateSpace sys(A, Matrix::Zero(6, 1), Matrix::Identity(6, 6));
  const Vector t = grid(301, 0.01);
  Vector x0(6);
  x0 << 1, 2, 3, 4, 5, 6;
  Matrix exact(t.size(), 6);
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const double s = t(k), decay = std::exp(-sigma * s), e2 = std::exp(-2 * s);
    exact(k, 2) = 3 * std::exp(-s);
    exact(k, 1) = decay * (std::cos(w * s) * 2 + std::sin(w * s) * 5);
    exact(k, 4) = decay * (-std::sin(w * s) * 2 + std::cos(w * s) * 5);
    exact(k, 0) = e2 * (1 + s * 4 + s * s / 2 * 6);
    exact(k, 3) = e2 * (4 + s * 6);
    exact(k, 5) = e2 * 6;
  }
  constexpr double kFewStepsTol = 1e-12;
  // One thread, the three groups dealt to two and to three threads, more threads than groups.
  for (const int threads : {1, 2, 3, 5}) {
    SCOPED_TRACE(threads);
    const SimulationResult r = lsim(sys, Matrix::Zero(t.size(), 1), t,
                                    {.x0 = x0, .keep_states = true, .threads = threads});
    EXPECT_TRUE(matrices_near(r.x, exact, kFewStepsTol));
    EXPECT_TRUE(matrices_near(r.y, exact, kFewStepsTol));
  }
}

// Oracle: the one-thread result. Threads take the modes in turn and sum their outputs, the first
// adding D·u: with feedthrough, an initial state and foh, the response of 30 modes over 3000
// samples (not a multiple of the blocks of samples) is the same to the rounding of that sum.
TEST(Lsim, ThreadsShareTheModesWithoutChangingTheResponse) {
  const Eigen::Index n = 60;
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  const StateSpace modal = random_modal(n / 2, 2, 3, 5.0, 0.01, false, rng);
  const StateSpace sys(modal.A(), modal.B(), modal.C(),
                       Matrix::NullaryExpr(3, 2, [&] { return normal(rng); }));
  const Vector t = grid(3000, 1e-3);
  Matrix u(t.size(), 2);
  u.col(0) = (7.0 * t.array()).sin();
  u.col(1) = (13.0 * t.array()).cos();
  const Vector x0 = Vector::NullaryExpr(n, [&] { return normal(rng); });
  const LsimOptions one{.hold = InputHold::foh, .x0 = x0, .keep_states = true, .threads = 1};
  const SimulationResult reference = lsim(sys, u, t, one);
  constexpr double kSumTol = 1e-13;  // a sum of 30 terms in another order
  for (const int threads : {2, 3, 4}) {
    SCOPED_TRACE(threads);
    LsimOptions options = one;
    options.threads = threads;
    const SimulationResult r = lsim(sys, u, t, options);
    EXPECT_TRUE(matrices_near(r.y, reference.y, kSumTol));
    EXPECT_TRUE(matrices_near(r.x, reference.x, kSumTol));
  }
  EXPECT_THAT([&] { lsim(sys, u, t, {.threads = -1}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("options.threads: expected >= 0, got -1")));
}

// Oracle: superposition. A model with 12 inputs (above the count whose input terms are formed
// inside each step, so they come from one product per block of samples) responds as the sum of
// its two 6-input halves (formed in the steps), for both holds, with feedthrough.
TEST(Lsim, ManyInputsAgreeWithTheSumOfTheirHalves) {
  std::mt19937 rng(23);
  std::normal_distribution<double> normal;
  const StateSpace modal = random_modal(20, 12, 2, 3.0, 0.01, true, rng);
  const Matrix D = Matrix::NullaryExpr(2, 12, [&] { return normal(rng); });
  const StateSpace all(modal.A(), modal.B(), modal.C(), D);
  const StateSpace first(modal.A(), modal.B().leftCols(6), modal.C(), D.leftCols(6));
  const StateSpace second(modal.A(), modal.B().rightCols(6), modal.C(), D.rightCols(6));
  const Vector t = grid(2100, 1e-3);
  const Matrix u = Matrix::NullaryExpr(t.size(), 12, [&] { return normal(rng); });
  constexpr double kSuperpositionTol = 1e-12;  // two sums of the same terms in other orders
  for (const InputHold hold : {InputHold::zoh, InputHold::foh}) {
    SCOPED_TRACE(hold == InputHold::zoh ? "zoh" : "foh");
    const Matrix y = lsim(all, u, t, {.hold = hold}).y;
    const Matrix halves = lsim(first, u.leftCols(6), t, {.hold = hold}).y +
                          lsim(second, u.rightCols(6), t, {.hold = hold}).y;
    EXPECT_TRUE(matrices_near(y, halves, kSuperpositionTol));
  }
}

// The recurrence x[k+1] = Φ x[k] + Γ0 u[k] + Γ1 u[k+1], y[k] = C x[k] + D u[k] one sample at a
// time with the dense Φ (Γ1 empty for a zero-order hold).
Matrix per_step_response(const StateSpace& sys, const SampledHold& hold, const Matrix& u,
                         const Vector& x0) {
  Matrix y(u.rows(), sys.ny());
  Vector x = x0;
  for (Eigen::Index k = 0; k < u.rows(); ++k) {
    const Vector uk = u.row(k).transpose();
    y.row(k) = (sys.C() * x + sys.D() * uk).transpose();
    if (k + 1 == u.rows()) break;
    Vector next = hold.Phi * x + hold.Gamma0 * uk;
    if (hold.Gamma1.size() > 0) next += hold.Gamma1 * u.row(k + 1).transpose();
    x = next;
  }
  return y;
}

// Oracle: the per-sample recurrence above. lsim forms the outputs of 1024 samples at a time as
// matrix products, and the input terms too for more than 8 inputs (in each step for fewer); over
// 2500 samples (block boundaries at 1024 and 2048) and 300 (shorter than one block), with an
// initial state and feedthrough, its response is the recurrence's to rounding: with 3 and 12
// inputs, a dense model (one 7×7 block of Φ) and a modal one (a real mode and 2×2 blocks) under
// both holds, and a discrete model, propagated as given.
TEST(Lsim, BlocksOfSamplesAgreeWithThePerSampleRecurrence) {
  std::mt19937 rng(31);
  std::normal_distribution<double> normal;
  const auto normals = [&](Eigen::Index r, Eigen::Index c) {
    return Matrix(Matrix::NullaryExpr(r, c, [&] { return normal(rng); }));
  };
  const Eigen::Index nd = 7, p = 2;
  const double h = 2e-3;
  constexpr double kRoundingTol = 1e-12;  // relative to the largest output
  for (const Eigen::Index m : {3, 12}) {
    const StateSpace dense(normals(nd, nd) - 4.0 * Matrix::Identity(nd, nd), normals(nd, m),
                           normals(p, nd), normals(p, m));
    const StateSpace oscillatory = random_modal(6, m, p, 4.0, 0.02, true, rng);
    Matrix A = Matrix::Zero(13, 13), B(13, m), C(p, 13);
    A.topLeftCorner(12, 12) = oscillatory.A();
    A(12, 12) = -3.0;
    B << oscillatory.B(), normals(1, m);
    C << oscillatory.C(), normals(p, 1);
    const StateSpace modal(A, B, C, normals(p, m));
    const StateSpace discrete(sampled_hold(dense.A(), dense.B(), h, Discretization::zoh).Phi,
                              dense.B(), dense.C(), dense.D(), h);
    for (const Eigen::Index N : {2500, 300}) {
      const Vector t = grid(N, h);
      const Matrix u = normals(N, m);
      for (const StateSpace* sys : {&dense, &modal, &discrete}) {
        const Vector x0 = normals(sys->nx(), 1);
        for (const InputHold hold : {InputHold::zoh, InputHold::foh}) {
          SCOPED_TRACE(::testing::Message()
                       << m << " inputs, " << N << " samples, " << sys->nx() << " states, "
                       << (sys->is_discrete() ? "discrete" : "continuous")
                       << (hold == InputHold::zoh ? ", zoh" : ", foh"));
          const SampledHold recurrence =
              sys->is_discrete() ? SampledHold{sys->A(), sys->B(), Matrix()}
                                 : sampled_hold(sys->A(), sys->B(), h,
                                                hold == InputHold::foh ? Discretization::foh
                                                                       : Discretization::zoh);
          const Matrix reference = per_step_response(*sys, recurrence, u, x0);
          const Matrix y = lsim(*sys, u, t, {.hold = hold, .x0 = x0}).y;
          const double scale = reference.cwiseAbs().maxCoeff();
          EXPECT_TRUE(matrices_near(Matrix(y / scale), Matrix(reference / scale), kRoundingTol));
        }
      }
    }
  }
}

// Oracle: x[k] = aᵏ x0 for a discrete model, which is propagated without resampling.
TEST(Lsim, DiscreteModelIsPropagatedDirectly) {
  const double a = 0.9, Ts = 0.5;
  const StateSpace sys(Matrix::Constant(1, 1, a), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                       Matrix::Zero(1, 1), Ts);
  const Vector t = grid(40, Ts);
  const Vector y = lsim(sys, Matrix::Zero(40, 1), t, {.x0 = Vector::Ones(1)}).y.col(0);
  for (Eigen::Index k = 0; k < 40; ++k) EXPECT_NEAR(y(k), std::pow(a, double(k)), 1e-14);
}

TEST(Lsim, TimeSeriesOutputIsNamedAfterTheModel) {
  const StateSpace sys = second_order(3.0, 0.5).with_output_names({"tip"});
  const TimeSeries in(grid(10, 0.1), Matrix::Ones(10, 1), "force");
  const TimeSeries out = lsim(sys, in);
  EXPECT_EQ(out.names(), std::vector<std::string>{"tip"});
  EXPECT_TRUE(matrices_near(out.t(), in.t(), 0.0));
}

// Oracle: the contract in time_response.hpp.
TEST(Lsim, RejectsANonUniformGrid) {
  Vector t = grid(10, 0.1);
  t(5) += 1e-4;  // 1e-3 of the step, above the 1e-6 tolerance
  EXPECT_THAT([&] { lsim(second_order(3, 0.5), Matrix::Ones(10, 1), t); },
              ThrowsMessage<InvalidArgument>(HasSubstr("uniform")));
  const StateSpace discrete(Matrix::Ones(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                            Matrix::Zero(1, 1), 0.2);
  EXPECT_THROW(lsim(discrete, Matrix::Ones(10, 1), grid(10, 0.1)), InvalidArgument);  // ≠ Ts
}

TEST(Lsim, RejectsAnInputWithTheWrongNumberOfColumns) {
  EXPECT_THAT([] { lsim(second_order(3, 0.5), Matrix::Ones(10, 3), grid(10, 0.1)); },
              ThrowsMessage<InvalidArgument>(
                  HasSubstr("must have 1 columns (one per model input), got 3")));
  EXPECT_THROW(lsim(second_order(3, 0.5), Matrix::Ones(9, 1), grid(10, 0.1)), InvalidArgument);
  EXPECT_THROW(
      lsim(second_order(3, 0.5), Matrix::Ones(10, 1), grid(10, 0.1), {.x0 = Vector::Ones(3)}),
      InvalidArgument);
}

// Oracle: e^{1000 t} overflows a double after t ≈ 0.71.
TEST(Lsim, AnOverflowingResponseIsANumericalError) {
  const StateSpace unstable(Matrix::Constant(1, 1, 1000.0), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  EXPECT_THROW(lsim(unstable, Matrix::Ones(101, 1), grid(101, 0.01)), NumericalError);
}

}  // namespace
}  // namespace quell
