// Model reduction of the thesis models against the printed matrices of Appendices K, L, M (up to
// the signs of the balanced states), the error bounds of balanced reduction (Glover 1984: σᵣ₊₁ ≤
// ‖G − G_r‖∞ ≤ 2·Σ discarded σ) and the exact DC gain of matched DC.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <random>

#include "dense_response.hpp"
#include "matrix_compare.hpp"
#include "quell/analysis/dcgain.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/reduction/modal_truncation.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell_test/modal_models.hpp"
#include "quell_test/thesis_models.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// The thesis prints two decimals: half a unit of the last digit, plus 0.005 for the rounding of
// the printed mode rows (two decimals too) that the models are built from.
constexpr double kPrinted = 0.01;
// Rounding level of the DC gain kept by matched DC (relative).
constexpr double kDcExact = 1e-10;
// Relative slack on the bounds: norm_hinf is accurate to 1e-10 relative.
constexpr double kBoundSlack = 1e-8;

// min over the signs s of the states from `first` on of max |(SAS, SB, CS) − printed|.
double printed_distance(const StateSpace& sys, const Matrix& A, const Matrix& B, const Matrix& C,
                        Index first) {
  const Index free = sys.nx() - first;
  double best = INFINITY;
  for (unsigned mask = 0; mask < (1u << free); ++mask) {
    Vector s = Vector::Ones(sys.nx());
    for (Index k = 0; k < free; ++k)
      if (mask & (1u << k)) s(first + k) = -1.0;
    const double distance =
        std::max({(s.asDiagonal() * sys.A() * s.asDiagonal() - A).cwiseAbs().maxCoeff(),
                  (s.asDiagonal() * sys.B() - B).cwiseAbs().maxCoeff(),
                  (sys.C() * s.asDiagonal() - C).cwiseAbs().maxCoeff()});
    best = std::min(best, distance);
  }
  return best;
}

ReductionOptions match_dc(Index order) {
  return {.method = ReductionMethod::match_dc, .order = order};
}

// A modal model without rigid modes reduced by matched DC (its D_r ≠ 0) to 10 states. Oracle:
// norm_hinf of the error system formed by quell::parallel, the way reduce computed it before
// norm_hinf_difference (the same modal search on blkdiag(A, A_r): equal to the rounding of G at
// the peak, 1e-11 relative); the oscillatory part is the model itself.
TEST(Reduce, HinfErrorIsTheNormOfTheFormedErrorSystem) {
  const StateSpace sys = testing::random_modal_model(60, 5e-5, 5.0, 5000.0, 3, 1, 7);
  const ReductionResult r =
      reduce(sys, {.method = ReductionMethod::match_dc,
                   .order = 10,
                   .rigid = {.rule = RigidSelection::Rule::count, .count = 0}});
  ASSERT_EQ(r.sys.nx(), 10);
  EXPECT_EQ(r.split.oscillatory.A(), sys.A());
  EXPECT_EQ(r.split.oscillatory.B(), sys.B());
  EXPECT_EQ(r.split.oscillatory.C(), sys.C());
  const StateSpace negated(r.sys.A(), r.sys.B(), -r.sys.C(), -r.sys.D());
  const double formed = norm_hinf(parallel(sys, negated)).value;
  EXPECT_NEAR(r.hinf_error.value() / formed, 1.0, 1e-11);
}

// Oracle: thesis Appendix K, A/B/C of the 4-state BMDC model as printed.
TEST(Reduce, CantileverAppendixK) {
  const ReductionResult r = reduce(testing::cantilever(), match_dc(4));
  ASSERT_EQ(r.sys.nx(), 4);
  Matrix A(4, 4), B(4, 1), C(1, 4);
  A << 0, 51.23, 0, 0, -51.23, 0, 0, 0, 0, 0, -0.02, -320.89, 0, 0, 320.89, -0.02;
  B << -0.16, -0.16, 0.13, -0.13;
  C << -0.16, 0.16, -0.13, -0.13;
  const double distance = printed_distance(r.sys, A, B, C, 0);
  std::printf("Appendix K BMDC: max deviation from the printed entries %.3g\n", distance);
  EXPECT_LE(distance, kPrinted);
  EXPECT_TRUE(r.split.rigid_modes.empty());
  EXPECT_LE(r.dc_gain_error.value(), kDcExact);
  EXPECT_LE(r.hinf_error.value(), r.error_bound.value() * (1 + kBoundSlack));
}

// Oracle: thesis Appendix L, the 8-state BMDC model as printed (rigid states unchanged).
TEST(Reduce, TwoLinkAppendixL) {
  const ReductionResult r = reduce(testing::two_link(), match_dc(8));
  ASSERT_EQ(r.sys.nx(), 8);
  EXPECT_EQ(r.split.rigid_modes, (std::vector<Index>{1, 2}));
  Matrix A = Matrix::Zero(8, 8), B(8, 3), C(1, 8);
  A(0, 1) = 1;
  A(2, 3) = 1;
  A(3, 2) = -1;
  A.bottomRightCorner(4, 4) << -0.01, -290.2, -0.07, -0.05, 290.2, -0.01, -0.05, -0.07, 0.06, 0.04,
      -0.01, -167.74, 0.04, 0.06, 167.74, -0.01;
  B << 0, 0, 0, 0.69, 0.22, 0.69, 0, 0, 0, -1.31, -0.42, 2.87, -0.06, -0.01, -0.17, 0.06, 0.01,
      0.17, 0.12, 0.03, -0.02, -0.12, -0.03, 0.02;
  C << 1.38, 0, 1.57, 0, 0.18, 0.18, 0.12, 0.12;
  const double distance = printed_distance(r.sys, A, B, C, 4);
  std::printf("Appendix L BMDC: max deviation from the printed entries %.3g\n", distance);
  EXPECT_LE(distance, kPrinted);
  EXPECT_LE(r.dc_gain_error.value(), kDcExact);
}

// Oracle: thesis Appendix M, the 10-state BMDC model as printed, with the thesis's rigid modes
// 1, 2, 4. The automatic split makes only modes 1 and 2 rigid (mode 4 is at 59.3 rad/s): then 6
// balanced states (three modes) and mode 4 is balanced with the others.
TEST(Reduce, FiveDofAppendixM) {
  ReductionOptions options = match_dc(10);
  options.rigid = RigidSelection::parse("1,2,4");
  const ReductionResult r = reduce(testing::five_dof(), options);
  ASSERT_EQ(r.sys.nx(), 10);
  Matrix A = Matrix::Zero(10, 10), B = Matrix::Zero(10, 3), C(1, 10);
  A(0, 1) = 1;
  A(2, 3) = 1;
  A(3, 2) = -0.63;
  A(4, 5) = 1;
  A(5, 4) = -3521;
  A(5, 5) = -0.01;
  A.bottomRightCorner(4, 4) << -0.01, 155, 0.01, 0.05, -155, -0.01, -0.05, -0.01, 0.01, 0.05, -0.01,
      -225, -0.05, -0.01, 225, -0.01;
  B << 0, 0, 0, 0.11, 0, 0, 0, 0, 0, -0.06, 0, 0.31, 0, 0, 0, -0.01, -0.37, 0.15, 0, 0.03, 0, 0,
      0.03, 0, 0, -0.03, 0, 0, 0.03, 0;
  C << 0.11, 0, 0.24, 0, -0.52, 0, -0.03, 0.03, 0.03, 0.03;
  // Entries the thesis prints to integers: ω² = 3521.79 as 3521, the balanced ω as 155 and 225.
  // They are checked to ±0.5 here and taken from the model (with the printed sign) below.
  Matrix printed_A = A;
  printed_A(5, 4) = r.sys.A()(5, 4);
  for (const auto& [i, j] : {std::pair{6, 7}, {7, 6}, {8, 9}, {9, 8}}) {
    EXPECT_NEAR(std::abs(r.sys.A()(i, j)), std::abs(A(i, j)), 0.5) << i << "," << j;
    printed_A(i, j) = std::copysign(std::abs(r.sys.A()(i, j)), A(i, j));
  }
  const double distance = printed_distance(r.sys, printed_A, B, C, 6);
  std::printf("Appendix M BMDC: max deviation from the printed entries %.3g\n", distance);
  EXPECT_LE(distance, kPrinted);
  EXPECT_NEAR(r.sys.A()(5, 4), -3521.79, 0.01);

  const ReductionResult automatic = reduce(testing::five_dof(), match_dc(10));
  EXPECT_EQ(automatic.split.rigid_modes, (std::vector<Index>{1, 2}));
  EXPECT_EQ(automatic.sys.nx(), 10);
  EXPECT_LE(automatic.dc_gain_error.value(), kDcExact);
  // Mode 4 has the largest HSVs of the automatic oscillatory part, so both 10-state models drop
  // the same HSVs: the same a-priori bound.
  EXPECT_NEAR(automatic.error_bound.value() / r.error_bound.value(), 1.0, 1e-6);
}

// Oracle: Glover's bounds σᵣ₊₁ ≤ ‖G − G_r‖∞ ≤ 2·Σᵢ₌ᵣ₊₁ σᵢ, for balanced truncation and singular
// perturbation alike, and the exact DC gain of matched DC.
TEST(Reduce, ErrorWithinBounds) {
  const StateSpace sys = testing::cantilever();
  for (const ReductionMethod method : {ReductionMethod::truncate, ReductionMethod::match_dc})
    for (const Index order : {2, 6, 10}) {
      const ReductionResult r = reduce(sys, {.method = method, .order = order});
      ASSERT_EQ(r.order, order);
      const double bound = r.error_bound.value();
      EXPECT_NEAR(bound, 2.0 * r.hsv.tail(40 - order).sum(), 1e-15);
      EXPECT_LE(r.hinf_error.value(), bound * (1 + kBoundSlack)) << order;
      EXPECT_GE(r.hinf_error.value(), r.hsv(order) * (1 - kBoundSlack)) << order;
      if (method == ReductionMethod::match_dc) {
        // Independent of dc_gain_error: dcgain of the full and the reduced model.
        const double full = dcgain(sys)(0, 0);
        EXPECT_NEAR(dcgain(r.sys)(0, 0) / full, 1.0, kDcExact);
      }
    }
}

// Oracle: the smallest order whose bound is within tol, from the HSVs.
TEST(Reduce, OrderFromTolerance) {
  const ReductionResult r =
      reduce(testing::cantilever(), {.method = ReductionMethod::truncate, .tol = 0.1});
  EXPECT_LE(r.error_bound.value(), 0.1);
  EXPECT_GT(2.0 * r.hsv.tail(40 - r.order + 2).sum(), 0.1);  // one mode fewer would not do
  EXPECT_EQ(r.order % 2, 0);
}

// Oracle: the balanced cantilever pairs its states (HSVs 5.1249, 5.1244, ...): order 3 splits
// the second mode and becomes 4.
TEST(Reduce, OrderSplittingAPairIsRoundedUp) {
  const ReductionResult r = reduce(testing::cantilever(), match_dc(3));
  EXPECT_EQ(r.order, 4);
  EXPECT_EQ(r.rounded_from, 3);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("rounded up to 4"), std::string::npos);
}

// Oracle: Appendix K, the printed Truncated model: the first 4 rows/columns of the full model.
TEST(Reduce, ModalTruncationAppendixK) {
  const StateSpace sys = testing::cantilever();
  const ReductionResult r = reduce(sys, {.method = ReductionMethod::modal, .order = 4});
  EXPECT_EQ(r.sys.A(), sys.A().topLeftCorner(4, 4));
  EXPECT_EQ(r.sys.B(), sys.B().topRows(4));
  EXPECT_EQ(r.sys.C(), sys.C().leftCols(4));
  EXPECT_FALSE(r.error_bound.has_value());
  EXPECT_GT(r.hinf_error.value(), 0.0);
  // The 2L2JM Truncated model keeps the rigid modes 1, 2 and modes 3, 4.
  const ReductionResult two =
      reduce(testing::two_link(), {.method = ReductionMethod::modal, .order = 8});
  EXPECT_EQ(two.sys.A(), testing::two_link().A().topLeftCorner(8, 8));
  EXPECT_EQ(modal_truncation(sys, 2).A(), r.sys.A());
}

// The issue-16 model (100 modes, ω log-uniform in 5…5000 rad/s, ζ = 5e-5, 3 inputs, 1 output),
// on which SLICOT AB13DD's QR algorithm did not converge: the reduction is the result, its H∞
// error a figure. Oracles: the error bounds of balanced truncation (Glover 1984) when the figure
// is there, a warning naming it when it is not; the reduced model's DC gain (matched DC) either
// way.
TEST(Reduce, ErrorFigureNeverFailsTheReduction) {
  const StateSpace sys = testing::random_modal_model(100, 5e-5, 5.0, 5000.0, 3, 1, 16);
  ReductionOptions options = match_dc(10);
  options.rigid = RigidSelection::parse("0");  // ζω = 2.5e-4 rad/s at 5 rad/s: not rigid
  const ReductionResult r = reduce(sys, options);
  ASSERT_EQ(r.sys.nx(), 10);
  EXPECT_TRUE(testing::matrices_near(dcgain(r.sys), dcgain(sys), kDcExact));
  if (r.hinf_error) {
    EXPECT_GE(*r.hinf_error, r.hsv(10) * (1.0 - kBoundSlack));
    EXPECT_LE(*r.hinf_error, r.error_bound.value() * (1.0 + kBoundSlack));
  } else {
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.back().find("the H-infinity error could not be computed"),
              std::string::npos)
        << r.warnings.back();
  }
}

// The cantilever with three unstable poles in front, a modal A: a real pole at +0.5 and the pair
// 0.1 ± 1.997j of the block [0 1; −4 0.2], both seen by the input and the output.
StateSpace unstable_cantilever() {
  const StateSpace stable = testing::cantilever();
  const Index n = stable.nx() + 3;
  Matrix A = Matrix::Zero(n, n), B(n, 1), C(1, n);
  A(0, 0) = 0.5;
  A.block(1, 1, 2, 2) << 0.0, 1.0, -4.0, 0.2;
  A.bottomRightCorner(stable.nx(), stable.nx()) = stable.A();
  B << 1.0, 0.0, 1.0, stable.B();
  C << 1e-3, 1e-3, 0.0, stable.C();
  return StateSpace(A, B, C, stable.D());
}

// The unstable poles of unstable_cantilever(), exactly.
const Complex kUnstablePoles[] = {{0.5, 0.0}, {0.1, std::sqrt(3.99)}, {0.1, -std::sqrt(3.99)}};

// Each of kUnstablePoles is a pole of `reduced` to `tol` (absolute), and `reduced` has no other
// unstable pole.
void expect_unstable_poles_kept(const StateSpace& reduced, double tol) {
  const ComplexVector kept = poles(reduced);
  for (const Complex lambda : kUnstablePoles)
    EXPECT_LE((kept.array() - lambda).abs().minCoeff(), tol) << lambda;
  EXPECT_EQ((kept.real().array() > 0.0).count(), 3);
}

// max over a log grid of σ_max(G(jω) − G_r(jω)) by dense solves: a lower bound on ‖G − G_r‖∞
// that needs neither model stable.
double sampled_error(const StateSpace& sys, const StateSpace& reduced) {
  double worst = 0.0;
  for (const double omega : Vector::LinSpaced(400, -1.0, 5.0))
    worst = std::max(worst, (testing::dense_response(sys, std::pow(10.0, omega)) -
                             testing::dense_response(reduced, std::pow(10.0, omega)))
                                .norm());
  return worst;
}

// Oracle: MATLAB balred's treatment of an unstable plant: the unstable poles kept exactly, the
// error ‖G − G_r‖ (sampled by dense solves, SISO: |·|) within Glover's bound 2·Σ discarded σ of
// the stable part, and matched DC's DC gain equal to the plant's (dcgain, an LU solve).
TEST(Reduce, UnstablePlantKeepsItsUnstablePoles) {
  // The kept blocks are copies of the plant's: their poles to the eigenvalue solver's rounding.
  constexpr double kModalCopies = 1e-12;
  const StateSpace sys = unstable_cantilever();
  for (const ReductionMethod method : {ReductionMethod::truncate, ReductionMethod::match_dc}) {
    const ReductionResult r = reduce(sys, {.method = method, .order = 9});
    ASSERT_EQ(r.order, 9);
    EXPECT_EQ(r.split.rigid.nx(), 3);
    EXPECT_EQ(r.split.rigid_modes, (std::vector<Index>{1, 2}));
    expect_unstable_poles_kept(r.sys, kModalCopies);
    const double bound = r.error_bound.value();
    EXPECT_LE(r.hinf_error.value(), bound * (1 + kBoundSlack));
    EXPECT_LE(sampled_error(sys, r.sys), bound * (1 + kBoundSlack));
    if (method == ReductionMethod::match_dc) {
      EXPECT_NEAR(dcgain(r.sys)(0, 0) / dcgain(sys)(0, 0), 1.0, kDcExact);
    }
  }
  // Modal truncation keeps the unstable modes (the first ones) and drops the last ones.
  const ReductionResult modal = reduce(sys, {.method = ReductionMethod::modal, .order = 7});
  expect_unstable_poles_kept(modal.sys, kModalCopies);
  EXPECT_LE(sampled_error(sys, modal.sys), modal.hinf_error.value() * (1 + kBoundSlack));
}

// Oracle: the same plant with its unstable states mixed with the first stable mode by a random
// rotation (a general A: the TB01KD split) gives the same Hankel singular values of its stable
// part (invariant under similarity), keeps the unstable poles, and its error is within the bound.
TEST(Reduce, UnstablePlantInGeneralCoordinates) {
  // TB01KD's Schur form has backward error ~n·eps·‖A‖ on ‖A‖_F ~ 1e9 (the fastest mode's ω²):
  // the kept poles move by about 1e-7 and the HSVs by 1e-7 relative.
  constexpr double kSchurBackward = 1e-6;
  const StateSpace modal = unstable_cantilever();
  std::mt19937 generator(18);
  std::normal_distribution<double> normal;
  Matrix M(5, 5);
  for (auto& x : M.reshaped()) x = normal(generator);
  Matrix T = Matrix::Identity(modal.nx(), modal.nx());
  T.topLeftCorner(5, 5) = M.householderQr().householderQ();
  const StateSpace sys(T.transpose() * modal.A() * T, T.transpose() * modal.B(), modal.C() * T,
                       modal.D());
  const ReductionResult r = reduce(sys, match_dc(9));
  const ReductionResult expected = reduce(modal, match_dc(9));
  EXPECT_EQ(r.split.rigid.nx(), 3);
  expect_unstable_poles_kept(r.sys, kSchurBackward);
  for (Index k = 0; k < 6; ++k) EXPECT_NEAR(r.hsv(k) / expected.hsv(k), 1.0, kSchurBackward) << k;
  EXPECT_LE(sampled_error(sys, r.sys), r.error_bound.value() * (1 + kSchurBackward));
}

TEST(Reduce, BadInput) {
  const StateSpace sys = testing::cantilever();
  EXPECT_THROW(reduce(sys, match_dc(41)), InvalidArgument);
  EXPECT_THROW(reduce(sys, {}), InvalidArgument);  // neither order nor tol
  EXPECT_THROW(reduce(sys, {.method = ReductionMethod::modal, .tol = 0.1}), InvalidArgument);
  EXPECT_THROW(reduce(testing::two_link(), match_dc(2)), InvalidArgument);  // < rigid part
  ReductionOptions all_rigid = match_dc(4);
  all_rigid.rigid.tol = 1e6;  // every mode "rigid": no stable part
  try {
    reduce(sys, all_rigid);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("no stable part"), std::string::npos) << e.what();
  }
  // Modal truncation that drops a rigid mode (the thesis's mode 4 of the 5-DOF arm).
  ReductionOptions drops = {.method = ReductionMethod::modal, .order = 6};
  drops.rigid = RigidSelection::parse("1,2,4");
  EXPECT_THROW(reduce(testing::five_dof(), drops), InvalidArgument);
}

}  // namespace
}  // namespace quell
