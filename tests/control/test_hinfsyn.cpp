// Tests of quell::hinfsyn / mixsyn. Oracles: a first-order problem whose optimal γ is derived by
// hand from the DGKF conditions (below); the closed-loop norm of the returned controller computed
// by quell::norm_hinf, which no controller can push below the optimum and the theory keeps at or
// below γ; closed-loop poles; Octave's hinfsyn on regular plants (published values, stored);
// the messages of the checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "control/first_order_problem.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/control/augw.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/spec_lists.hpp"

namespace quell {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

using testing::first_order_problem;
using testing::kGammaTol;
using testing::kNormSlack;
using testing::kRounding;
using testing::optimal_gamma;

void expect_optimal(const HinfResult& r, double gamma_opt, double tol) {
  EXPECT_GE(r.gamma, gamma_opt * (1.0 - kRounding));
  EXPECT_LE(r.gamma, gamma_opt / (1.0 - tol) * (1.0 + kRounding));
  // No stabilizing controller does better than γ_opt; the theory gives ≤ γ.
  EXPECT_GE(r.closed_loop_hinf.value(), gamma_opt * (1.0 - kNormSlack));
  EXPECT_LE(r.closed_loop_hinf.value(), r.gamma * (1.0 + kNormSlack));
  for (const Complex& pole : r.closed_loop_poles) EXPECT_LT(pole.real(), 0.0);
}

TEST(Hinfsyn, UnstableFirstOrderReachesTheHandDerivedOptimum) {
  const HinfResult r = hinfsyn(first_order_problem(1.0), 1, 1, {.gamma_tol = kGammaTol});
  expect_optimal(r, optimal_gamma(1.0), kGammaTol);
  EXPECT_EQ(r.shift_used, 0.0);
  EXPECT_GT(r.iterations, 5);
  EXPECT_EQ(r.K.nx(), 1);
  EXPECT_EQ(r.K.input_names().front(), "y3");
  EXPECT_EQ(r.K.output_names().front(), "u3");
}

// Oracle: the same closed form at a = 0 (a pole on the axis, yet the problem is regular: the
// jω-axis rank conditions hold), solved without a shift.
TEST(Hinfsyn, IntegratorWithoutShiftReachesSqrtTwo) {
  const HinfResult r =
      hinfsyn(first_order_problem(0.0), 1, 1, {.gamma_tol = kGammaTol, .shift = 0.0});
  expect_optimal(r, std::sqrt(2.0), kGammaTol);
}

// Oracle: with the automatic shift the design runs on a = ε (ε = 1e-3: no other pole, so the
// cap 1e-3·max(1, ρ(A))), whose optimum is ε + √(ε² + 2) by the same closed form; the true loop
// has every pole at Re ≤ −ε and a norm ≤ γ, and still no better than √2.
TEST(Hinfsyn, AutomaticShiftOnAnAxisPole) {
  const HinfResult r = hinfsyn(first_order_problem(0.0), 1, 1, {.gamma_tol = kGammaTol});
  const double eps = 1e-3;
  EXPECT_DOUBLE_EQ(r.shift_used, eps);
  EXPECT_GE(r.gamma, optimal_gamma(eps) * (1.0 - kRounding));
  EXPECT_LE(r.gamma, optimal_gamma(eps) / (1.0 - kGammaTol) * (1.0 + kRounding));
  EXPECT_GE(r.closed_loop_hinf.value(), std::sqrt(2.0) * (1.0 - kNormSlack));
  EXPECT_LE(r.closed_loop_hinf.value(), r.gamma * (1.0 + kNormSlack));
  for (const Complex& pole : r.closed_loop_poles) EXPECT_LE(pole.real(), -eps * (1.0 - 1e-6));
  EXPECT_FALSE(r.warnings.empty());
}

TEST(Hinfsyn, BracketFromTheUser) {
  const StateSpace P = first_order_problem(1.0);
  // γ_min = 3 lies above the optimum (closed form): the central controller at γ = 3 is returned,
  // and γ is the norm it achieves — at most 3, at least the optimum, and the closed-loop norm
  // computed independently (no shift on this stable plant).
  const HinfResult r = hinfsyn(P, 1, 1, {.gamma_min = 3.0, .gamma_max = 10.0});
  EXPECT_LE(r.gamma, 3.0 * (1.0 + kRounding));
  EXPECT_GE(r.gamma, optimal_gamma(1.0) * (1.0 - kRounding));
  EXPECT_NEAR(r.gamma, r.closed_loop_hinf.value(), kNormSlack * r.gamma);
  try {
    hinfsyn(P, 1, 1, {.gamma_min = 1.0, .gamma_max = 2.0});
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gamma_max = 2 is not achievable"));
  }
  const HinfResult bracketed = hinfsyn(P, 1, 1, {.gamma_min = 2.0, .gamma_max = 4.0});
  expect_optimal(bracketed, optimal_gamma(1.0), 1e-3);
}

void expect_invalid(const StateSpace& P, Eigen::Index nmeas, Eigen::Index ncon,
                    const HinfOptions& options, const std::string& text) {
  try {
    hinfsyn(P, nmeas, ncon, options);
    FAIL() << "expected InvalidArgument containing: " << text;
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr(text));
  }
}

TEST(Hinfsyn, RejectsPartitionsAndOptions) {
  const StateSpace P = first_order_problem(1.0);
  expect_invalid(P, 1, 3, {}, "ncon = 3 does not fit P with 3 inputs");
  expect_invalid(P, 0, 1, {}, "nmeas = 0 does not fit P");
  expect_invalid(P, 3, 1, {}, "nmeas = 3 does not fit P with 3 outputs");
  expect_invalid(P, 1, 1, {.gamma_min = 5.0, .gamma_max = 2.0}, "gamma bounds are inverted");
  expect_invalid(P, 1, 1, {.gamma_tol = 0.0}, "gamma_tol must be in (0, 1)");
  expect_invalid(P, 1, 1, {.shift = -2.0}, "shift must be -1");
}

// A two-state plant built around first_order_problem's signals, with one bad property each.
struct TwoState {
  Matrix A = Matrix::Identity(2, 2), B1, B2, C1, C2, D12, D21;
};

StateSpace assemble(const TwoState& t) {
  const Eigen::Index nw = t.B1.cols(), nu = t.B2.cols(), nz = t.C1.rows(), ny = t.C2.rows();
  Matrix B(2, nw + nu), C(nz + ny, 2), D = Matrix::Zero(nz + ny, nw + nu);
  B << t.B1, t.B2;
  C << t.C1, t.C2;
  D.topRightCorner(nz, nu) = t.D12;
  D.bottomLeftCorner(ny, nw) = t.D21;
  return StateSpace(t.A, B, C, D).with_state_names({"alpha", "beta"});
}

TwoState regular() {
  TwoState t;
  t.A << 1.0, 0.0, 0.0, -2.0;
  t.B1 = Matrix::Identity(2, 3);
  t.B2 = Matrix::Ones(2, 1);
  t.C1 = Matrix::Zero(3, 2);
  t.C1.topRows(2).setIdentity();
  t.C2 = Matrix::Ones(1, 2);
  t.D12 = Matrix::Zero(3, 1);
  t.D12(2, 0) = 1.0;
  t.D21 = Matrix::Zero(1, 3);
  t.D21(0, 2) = 1.0;
  return t;
}

TEST(Hinfsyn, AssumptionMessagesNameTheCondition) {
  EXPECT_NO_THROW(hinfsyn(assemble(regular()), 1, 1));
  TwoState t = regular();
  t.B2 << 0.0, 1.0;  // the unstable state alpha (λ = 1) cannot be reached
  expect_invalid(assemble(t), 1, 1, {},
                 "(A, B2) is not stabilizable: the mode at lambda = 1+0i (1 rad/s)");
  expect_invalid(assemble(t), 1, 1, {}, "largest at state alpha");
  t = regular();
  t.C2 << 0.0, 1.0;  // alpha is not seen by y
  expect_invalid(assemble(t), 1, 1, {}, "(C2, A) is not detectable");
  t = regular();
  t.D12.setZero();
  expect_invalid(assemble(t), 1, 1, {}, "D12 (z from the control inputs, 3x1) does not have full");
  t = regular();
  t.D21.setZero();
  expect_invalid(assemble(t), 1, 1, {}, "D21 (the measurements from w, 1x3) does not have full");
}

// Oracle (by hand): x' = −x + u, z = [x − u; x − u; ...]: the transfer u → z is −s/(s + 1), a
// zero at s = 0; dually for w → y.
TEST(Hinfsyn, AxisConditionMessagesNameTheFrequency) {
  Matrix B(1, 2), C(3, 1), D = Matrix::Zero(3, 2);
  B << 1.0, 1.0;
  C << 1.0, 1.0, 1.0;
  D(0, 1) = -1.0;
  D(1, 1) = -1.0;
  D(2, 0) = 1.0;
  expect_invalid(StateSpace(-Matrix::Identity(1, 1), B, C, D), 1, 1, {},
                 "[A - jwI, B2; C1, D12] loses column rank at w = 0 rad/s");
  Matrix B4(1, 3), C4(2, 1), D4 = Matrix::Zero(2, 3);
  B4 << 1.0, 1.0, 1.0;
  C4 << 1.0, 1.0;
  D4(0, 2) = 1.0;
  D4(1, 0) = -1.0;
  D4(1, 1) = -1.0;
  expect_invalid(StateSpace(-Matrix::Identity(1, 1), B4, C4, D4), 1, 1, {},
                 "[A - jwI, B1; C2, D21] loses row rank at w = 0 rad/s");
}

// Oracle: a double integrator in MATLAB's tracking form (S/KS): r does not drive G, so the
// rigid mode makes [A, B1; C2, D21] lose row rank at ω = 0 (the thesis's failed S/KS mixsyn);
// the automatic shift makes it solvable and the loop on the unshifted plant is stable with its
// norm (norm_hinf) ≤ γ.
TEST(Mixsyn, DoubleIntegratorNeedsTheShift) {
  Matrix A(2, 2);
  A << 0.0, 1.0, 0.0, 0.0;
  const StateSpace G(A, Matrix(Matrix::Identity(2, 2).col(1)),
                     Matrix(Matrix::Identity(2, 2).row(0)));
  const StateSpace Ws = makeweight(100.0, 1.0, 0.5), Wu = weight_gain(0.1);
  try {
    mixsyn(G, Ws, Wu, std::nullopt, {}, {.shift = 0.0});
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("[A - jwI, B1; C2, D21] loses row rank at w = 0 rad/s"));
  }
  const HinfResult r = mixsyn(G, Ws, Wu, std::nullopt);
  EXPECT_GT(r.shift_used, 0.0);
  const StateSpace loop = lft(augw(G, Ws, Wu, std::nullopt), r.K);
  EXPECT_EQ(stability(loop), Stability::stable);
  EXPECT_NEAR(norm_hinf(loop).value, r.closed_loop_hinf.value(), 1e-8 * r.closed_loop_hinf.value());
  EXPECT_LE(r.closed_loop_hinf.value(), r.gamma * (1.0 + kNormSlack));
}

}  // namespace
}  // namespace quell

namespace quell {
namespace {

// Published values: Octave 7.3.0, control 3.4.0 (Debian 12), hinfsyn(P, nmeas, ncon, "tolgam",
// 1e-6) on these two plants written by quell::write_model and loaded with ss(A, B, C, D)
// (bench/compare_octave_hinfsyn.sh repeats the run): γ = 0.5627498949 and 0.4996062824.
constexpr double kOctaveAgreement = 0.01;  // the 1 %; measured: 1e-6 and 2e-8

TEST(Hinfsyn, TrackingFormAgreesWithOctave) {
  const StateSpace G = weight_tf({10.0}, {1.0, 6.0, 5.0});  // 10/((s + 1)(s + 5))
  const StateSpace P = augw(G, makeweight(100.0, 1.0, 0.5), weight_gain(0.1), std::nullopt);
  const HinfResult r = hinfsyn(P, 1, 1, {.gamma_tol = 1e-6});
  EXPECT_NEAR(r.gamma, 0.5627498949, kOctaveAgreement * 0.5627498949);
  EXPECT_LE(r.closed_loop_hinf.value(), r.gamma * (1.0 + kNormSlack));
}

TEST(Hinfsyn, DisturbanceFormAgreesWithOctave) {
  // Two modes (2 and 10 rad/s, ζ = 0.02), inputs [d, u1, u2], one output.
  Matrix A = Matrix::Zero(4, 4);
  A(0, 1) = 1.0;
  A(1, 0) = -4.0;
  A(1, 1) = -2.0 * 0.02 * 2.0;
  A(2, 3) = 1.0;
  A(3, 2) = -100.0;
  A(3, 3) = -2.0 * 0.02 * 10.0;
  Matrix B(4, 3), C(1, 4);
  B << 0.0, 0.0, 0.0, 1.0, 0.5, -0.2, 0.0, 0.0, 0.0, 0.3, 1.0, 0.8;
  C << 1.0, 0.0, 0.5, 0.0;
  const StateSpace G = StateSpace(A, B, C).with_input_groups({{"disturbance", {0}}});
  const StateSpace P = augw(G, makeweight(50.0, 3.0, 0.2), makeweight(0.05, 50.0, 2.0),
                            weight_gain(0.1), {.sensor_noise = 0.01});
  const HinfResult r = hinfsyn(P, 1, 2, {.gamma_tol = 1e-6});
  EXPECT_NEAR(r.gamma, 0.4996062824, kOctaveAgreement * 0.4996062824);
  EXPECT_LE(r.closed_loop_hinf.value(), r.gamma * (1.0 + kNormSlack));
}

// The thesis's 2L2JM (40 states from the modal table, a rigid mode at 0 and the printed 1 rad/s
// mode, ζ = 5e-5), disturbance form: tip displacement weighted and measured (with a small
// sensor noise so that D21 has full row rank), both joint torques weighted. Oracle: the loop
// closed here with lft and checked by poles and norm_hinf independently, every pole at Re ≤ −ε;
// and Octave 7.3.0's hinfsyn on the same plant (bench/compare_octave_hinfsyn.sh: γ = 1.0000).
TEST(Hinfsyn, TwoLinkArmStabilizedOnTheUnshiftedPlant) {
  const ModalModel modes = read_modal_table(testing::example("two_link/twolink_modes.csv"));
  const StateSpace G =
      modal_state_space(
          modes, testing::inputs({"tau1=hinge_rot", "d=L6_disp:disturbance", "tau2=middle_rot"}),
          testing::outputs({"tip=tip_disp"}), ModalDamping::uniform(5e-5))
          .sys;
  const StateSpace Ws = makeweight(1e3, 10.0, 0.1), Wu = weight_gain(1e-2);
  const StateSpace P = augw(G, Ws, Wu, std::nullopt, {.sensor_noise = 1e-3});
  const HinfResult r = hinfsyn(P, 1, 2);
  // Half the decay of the 1 rad/s mode (ζω = 5e-5), to the rounding of that pole's real part
  // (eps·|λ| / |Re λ| ≈ 2e-12 relative).
  EXPECT_NEAR(r.shift_used, 2.5e-5, 1e-10 * 2.5e-5);
  const StateSpace loop = lft(P, r.K);
  for (const Complex& pole : poles(loop)) EXPECT_LE(pole.real(), -r.shift_used * (1.0 - 1e-6));
  EXPECT_NEAR(norm_hinf(loop).value, r.closed_loop_hinf.value(), 1e-8 * r.closed_loop_hinf.value());
  EXPECT_LE(r.closed_loop_hinf.value(), r.gamma * (1.0 + kNormSlack));
  // Octave's hinfsyn on the unshifted plant reports γ = ‖Fl‖∞ = 1.0000 (measured 1.014 here).
  EXPECT_LE(r.closed_loop_hinf.value(), 1.05);
}

}  // namespace
}  // namespace quell
