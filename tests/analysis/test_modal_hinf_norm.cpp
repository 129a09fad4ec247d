// The modal H∞ search of norm_hinf against closed forms (one mode; well separated modes to their
// interaction bound), an extended-precision frequency sweep of the issue-16 models (ω log-uniform
// in 5 .. 5000 rad/s, ζ = 5e-5, 3 inputs, 1 output, seeded: 200, 800 and 2000 states), the same
// error system with its reduced part in modal and in dense form, its norm by norm_hinf_difference
// (without forming it) against the formed one, and the level-set fallback of linf_norm on a
// similarity-transformed (non-modal) copy.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

#include "analysis/modal_hinf_norm.hpp"
#include "quell/analysis/norm_hinf_difference.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/linf_norm.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace modal_hinf_test {
namespace {

using Index = Eigen::Index;
using LongComplex = std::complex<long double>;

constexpr double zeta = 5e-5;
constexpr double inf = std::numeric_limits<double>::infinity();
// The grid certifies value·(1 + 1e-9) (the floor of norm_hinf's certificate, documented in
// norms.hpp); the value is a refined peak, exact to the rounding of G there, ≈ ε/ζ ≈ 4e-12.
constexpr double kCertificateTol = 1e-9;
constexpr double kPeakRounding = 1e-11;

// σ_max(G(jω)) for one output (p = 1: the Euclidean norm of the row G(jω)), summed block by
// block in long double from A's 2×2 blocks by Cramer's rule: independent of quell's evaluators.
long double gain_long_double(const StateSpace& sys, long double w) {
  const LongComplex s(0.0L, w);
  Eigen::Matrix<LongComplex, 1, Eigen::Dynamic> g = sys.D().cast<LongComplex>();
  for (Index k = 0; k < sys.nx(); k += 2) {
    const long double a = sys.A()(k, k), b = sys.A()(k, k + 1), c = sys.A()(k + 1, k),
                      d = sys.A()(k + 1, k + 1);
    const LongComplex det = (s - a) * (s - d) - b * c;
    for (Index j = 0; j < sys.nu(); ++j) {
      const long double b0 = sys.B()(k, j), b1 = sys.B()(k + 1, j);
      const LongComplex x0 = ((s - d) * b0 + b * b1) / det, x1 = (c * b0 + (s - a) * b1) / det;
      g(j) += static_cast<long double>(sys.C()(0, k)) * x0 +
              static_cast<long double>(sys.C()(0, k + 1)) * x1;
    }
  }
  long double sum = 0.0L;
  for (Index j = 0; j < g.size(); ++j) sum += std::norm(g(j));
  return std::sqrt(sum);
}

struct SweepPeak {
  long double value = 0.0L, frequency = 0.0L;
};

// The gain at every mode's undamped frequency ω_k; around each mode where that is within 0.8 of
// the largest, 201 points within ±10ζω_k, then five times 41 points within ±2 spacings of the
// best (final spacing 1e-6·ζω_k: the sweep falls short of the peak by (spacing/2ζω)²/2 ≈ 1e-13
// relative). Skipping the other modes is safe while the sum of the other modes near a peak P is
// below P/9: the gain at ω_k is then ≥ (P − R), the local peak ≤ P + R, and (P − R)/(P + R) ≥ 0.8.
SweepPeak sweep_peak(const StateSpace& sys) {
  std::vector<long double> omega;
  std::vector<long double> coarse;
  for (Index k = 0; k < sys.nx(); k += 2) {
    const long double w = std::sqrt(-static_cast<long double>(sys.A()(k + 1, k)));
    omega.push_back(w);
    coarse.push_back(gain_long_double(sys, w));
  }
  const long double largest = *std::max_element(coarse.begin(), coarse.end());
  SweepPeak best;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    if (coarse[k] < 0.8L * largest) continue;
    long double lo = omega[k] * (1 - 10 * zeta), hi = omega[k] * (1 + 10 * zeta);
    for (int stage = 0, points = 201; stage < 6; ++stage, points = 41) {
      const long double step = (hi - lo) / (points - 1);
      SweepPeak local;
      for (int i = 0; i < points; ++i) {
        const long double w = lo + i * step, value = gain_long_double(sys, w);
        if (value > local.value) local = {value, w};
      }
      if (local.value > best.value) best = local;
      lo = local.frequency - 2 * step;
      hi = local.frequency + 2 * step;
    }
  }
  return best;
}

StateSpace issue_model(Index states, unsigned seed) {
  return testing::random_modal_model(states / 2, zeta, 5.0, 5000.0, 3, 1, seed);
}

void expect_matches_sweep(const StateSpace& sys, const char* name) {
  const auto start = std::chrono::steady_clock::now();
  const HinfNorm norm = norm_hinf(sys);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const SweepPeak sweep = sweep_peak(sys);
  EXPECT_EQ(norm.method, HinfMethod::modal_grid) << name;
  // The sweep samples the gain: it never exceeds the certified bound, and the refined peak is
  // within the rounding of G of the sweep's best.
  EXPECT_LE(double(sweep.value), norm.upper_bound) << name;
  EXPECT_NEAR(norm.value / double(sweep.value), 1.0, kPeakRounding) << name;
  EXPECT_LE(norm.upper_bound, norm.value * (1 + kCertificateTol) * (1 + 1e-15)) << name;
  EXPECT_NEAR(norm.peak_frequency / double(sweep.frequency), 1.0, 1e-6) << name;
  std::printf("%s: hinf %.15g at %.12g rad/s, sweep %.15Lg, %.3f s\n", name, norm.value,
              norm.peak_frequency, sweep.value, seconds);
}

// Oracle: extended-precision sweep. The issue's 200-state model (AB13DD fails on it: see
// Ab13ddFailureFallsBackToLevelSet).
TEST(ModalHinf, Issue200StatesMatchesLongDoubleSweep) {
  expect_matches_sweep(issue_model(200, 16), "200 states");
}

TEST(ModalHinf, Issue800StatesMatchesLongDoubleSweep) {
  expect_matches_sweep(issue_model(800, 8), "800 states");
}

TEST(ModalHinf, Issue2000StatesMatchesLongDoubleSweep) {
  expect_matches_sweep(issue_model(2000, 20), "2000 states");
}

// Oracle: closed form for well separated modes (ω = 10, 100, 1000 rad/s, ζ = 1e-3, 2 inputs and 2
// outputs). Mode k alone is c_k b_kᵀ/(s² + 2ζω_k s + ω_k²), of peak ‖c_k‖‖b_k‖/(2ζω_k²√(1 − ζ²));
// near it (|ω − ω_k| ≤ 1 % of ω_k) the others add at most Σ_j ‖c_j‖‖b_j‖/|ω_j² − ω²|: the norm
// is the largest peak to within that interaction bound.
TEST(ModalHinf, SeparatedModesMatchClosedForm) {
  const double z = 1e-3;
  const Vector omega = (Vector(3) << 10.0, 100.0, 1000.0).finished();
  Matrix B = Matrix::Zero(6, 2), C = Matrix::Zero(2, 6);
  const double scale[3] = {1.0, 40.0, 900.0};
  for (Index k = 0; k < 3; ++k) {
    B.row(2 * k + 1) << scale[k] * 0.6, scale[k] * -0.8;
    C.col(2 * k) << 1.0, 2.0;
  }
  const StateSpace sys = testing::modal_model(omega, z, B, C);
  double best = 0.0, interaction = 0.0;
  for (Index k = 0; k < 3; ++k) {
    const double gain = B.row(2 * k + 1).norm() * C.col(2 * k).norm();
    const double peak = gain / (2 * z * omega(k) * omega(k) * std::sqrt(1 - z * z));
    double others = 0.0;
    for (Index j = 0; j < 3; ++j) {
      if (j == k) continue;
      const double near = omega(k) * (omega(j) > omega(k) ? 1.01 : 0.99);
      others += B.row(2 * j + 1).norm() * C.col(2 * j).norm() /
                std::abs(omega(j) * omega(j) - near * near);
    }
    if (peak > best) {
      best = peak;
      interaction = others;
    }
  }
  const HinfNorm norm = norm_hinf(sys);
  EXPECT_EQ(norm.method, HinfMethod::modal_grid);
  EXPECT_NEAR(norm.value, best, interaction);
  EXPECT_NEAR(norm.peak_frequency, omega(0), 0.01 * omega(0));
}

// The three slowest modes of a modal model (its 2×2 blocks sorted by ω): their states, and their
// A with each ω² scaled by 1.004 (ω · 1.002): a reduced model near, not equal to, the model's part.
struct SlowModes {
  std::vector<Index> states;
  Matrix A;
};

SlowModes three_slowest_modes_shifted(const StateSpace& full) {
  std::vector<std::pair<double, Index>> omega;
  for (Index k = 0; k < full.nx() / 2; ++k) omega.emplace_back(-full.A()(2 * k + 1, 2 * k), k);
  std::sort(omega.begin(), omega.end());
  SlowModes slow;
  for (std::size_t i = 0; i < 3; ++i) {
    slow.states.push_back(2 * omega[i].second);
    slow.states.push_back(2 * omega[i].second + 1);
  }
  slow.A = full.A()(slow.states, slow.states);
  for (Index k = 0; k < 6; k += 2) slow.A(k + 1, k) *= 1.004;
  return slow;
}

// The error system G − G_r of a reduction as quell::reduce builds it (quell::parallel): A =
// blkdiag(A modal, A_r), here G_r the three lowest modes of G with 0.2 % frequency errors and the
// sign of C reversed. Oracle: the same system with A_r in modal form (the pure modal search) and
// the long-double sweep of it; the dense realization of A_r (a similarity transform) takes the
// modal-plus-dense search, whose Hessenberg evaluation differs by rounding only.
TEST(ModalHinf, ErrorSystemWithDenseBlockMatchesModalForm) {
  const StateSpace full = issue_model(60, 4);
  const SlowModes slow = three_slowest_modes_shifted(full);
  const StateSpace reduced_modal(slow.A, full.B()(slow.states, Eigen::all),
                                 -full.C()(Eigen::all, slow.states), full.D());
  const auto error_system = [&](const StateSpace& reduced) {
    Matrix A = Matrix::Zero(66, 66), B(66, 3), C(1, 66);
    A.topLeftCorner(60, 60) = full.A();
    A.bottomRightCorner(6, 6) = reduced.A();
    B << full.B(), reduced.B();
    C << full.C(), reduced.C();
    return StateSpace(A, B, C);
  };
  const StateSpace modal = error_system(reduced_modal);
  const StateSpace dense = error_system(testing::similarity_transformed(reduced_modal, 9));
  const HinfNorm reference = norm_hinf(modal);
  const HinfNorm norm = norm_hinf(dense);
  const SweepPeak sweep = sweep_peak(modal);
  EXPECT_EQ(norm.method, HinfMethod::modal_grid);
  EXPECT_LE(double(sweep.value), reference.upper_bound);
  EXPECT_NEAR(reference.value / double(sweep.value), 1.0, kPeakRounding);
  // The dense block's rounding (cond(T)·ε relative at the reduced poles, amplified by 1/ζ near
  // them) could perturb the norm (measured: equal to the last digit); 1e-9 is the certificate's
  // own tolerance.
  EXPECT_NEAR(norm.value / reference.value, 1.0, kCertificateTol);
  EXPECT_LE(norm.upper_bound, norm.value * (1 + kCertificateTol) * (1 + 1e-15));
}

// norm_hinf_difference(G, G_r) of a pair like the one above, with feedthroughs that differ (as a
// matched-DC reduction's do). Oracle: norm_hinf of the difference formed by quell::parallel (the
// same search on the n + r states of blkdiag(A, A_r): equal to rounding), and the long-double
// sweep of the error system with G_r in modal form.
TEST(ModalHinf, DifferenceMatchesFormedErrorSystem) {
  const StateSpace base = issue_model(60, 4);
  const StateSpace full(base.A(), base.B(), base.C(), (Matrix(1, 3) << 0.5, -1, 2).finished());
  const SlowModes slow = three_slowest_modes_shifted(full);
  const StateSpace reduced_modal(slow.A, full.B()(slow.states, Eigen::all),
                                 full.C()(Eigen::all, slow.states),
                                 (Matrix(1, 3) << 0.25, 0, 1).finished());
  const StateSpace reduced = testing::similarity_transformed(reduced_modal, 9);
  Matrix A = Matrix::Zero(66, 66), B(66, 3), C(1, 66);
  A.topLeftCorner(60, 60) = full.A();
  A.bottomRightCorner(6, 6) = reduced_modal.A();
  B << full.B(), reduced_modal.B();
  C << full.C(), -reduced_modal.C();
  const StateSpace modal_error(A, B, C, full.D() - reduced_modal.D());
  const StateSpace negated(reduced.A(), reduced.B(), -reduced.C(), -reduced.D());
  const HinfNorm difference = norm_hinf_difference(full, reduced);
  const HinfNorm formed = norm_hinf(parallel(full, negated));
  const SweepPeak sweep = sweep_peak(modal_error);
  EXPECT_EQ(difference.method, HinfMethod::modal_grid);
  EXPECT_NEAR(difference.value / formed.value, 1.0, kPeakRounding);
  EXPECT_NEAR(difference.peak_frequency / formed.peak_frequency, 1.0, 1e-9);
  EXPECT_LE(double(sweep.value), difference.upper_bound);
  // The dense realization's rounding, as in ErrorSystemWithDenseBlockMatchesModalForm.
  EXPECT_NEAR(difference.value / double(sweep.value), 1.0, kCertificateTol);
  // A general (non-modal) G takes the formed difference: the same result as forming it.
  const StateSpace general = testing::similarity_transformed(issue_model(8, 5), 3);
  EXPECT_EQ(norm_hinf_difference(general, reduced).value,
            norm_hinf(parallel(general, negated)).value);
}

// Oracle: the contract of norm_hinf_difference: each mismatch named.
TEST(ModalHinf, DifferenceRejectsMismatchedModels) {
  const StateSpace full = issue_model(20, 6);
  EXPECT_THAT([&] { norm_hinf_difference(full, StateSpace::gain(Matrix::Zero(1, 2))); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr(
                  "sys has 1 outputs and 3 inputs, reduced 1 and 2: expected the same")));
  EXPECT_THAT([&] { norm_hinf_difference(full, StateSpace::gain(Matrix::Zero(1, 3), 0.01)); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("sys has Ts = 0, reduced Ts = 0.01")));
  EXPECT_THAT([&] { norm_hinf_difference(full, full, 1.5); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("tol must be in [0, 1), got 1.5")));
}

// Oracle: a second method. linf_norm's level-set fallback (what it returns where AB13DD fails;
// called directly here) on a dense similarity transform of an issue-like model agrees with the
// modal search on the modal form. Rounding in the transformed model, ≈ cond(T)·ε·ω/(ζω) at the
// peaks, allows 1e-7 (measured ≤ 2e-8 on 80–150-state models).
constexpr double kTransformedTol = 1e-7;

TEST(ModalHinf, LevelSetFallbackOnDenseRealizationMatchesModal) {
  const StateSpace sys = issue_model(80, 1);
  const StateSpace general = testing::similarity_transformed(sys, 2);
  const HinfNorm modal = norm_hinf(sys);
  const PeakGain fallback = linf_norm_level_set(general.A(), general.B(), general.C(), general.D());
  EXPECT_EQ(fallback.method, PeakGainMethod::level_set);
  EXPECT_NEAR(fallback.value / modal.value, 1.0, kTransformedTol);
  EXPECT_NEAR(fallback.frequency / modal.peak_frequency, 1.0, 1e-6);
}

// Oracle: a second method. On the issue's 200-state model AB13DD fails ("the QR/QZ algorithm did
// not converge"); linf_norm then returns its level-set iteration, which agrees with the modal
// search (both evaluate the same modal model: to the rounding of G at the peak).
TEST(ModalHinf, Ab13ddFailureFallsBackToLevelSet) {
  const StateSpace sys = issue_model(200, 16);
  const PeakGain peak = linf_norm(sys.A(), sys.B(), sys.C(), sys.D());
  EXPECT_EQ(peak.method, PeakGainMethod::level_set);
  EXPECT_NEAR(peak.value / norm_hinf(sys).value, 1.0, kPeakRounding);
}

// Oracle: a second method. σ_max of two rows or two columns in closed form (the 2×2 Gram
// matrix's larger eigenvalue) against AB13DD on a dense realization: 2 inputs and 3 outputs, and
// 3 inputs and 2 outputs.
TEST(ModalHinf, TwoRowsOrTwoColumnsMatchTheGeneralPath) {
  for (const auto& [inputs, outputs] : {std::pair{2, 3}, std::pair{3, 2}}) {
    const StateSpace sys = testing::random_modal_model(10, 1e-2, 5.0, 500.0, inputs, outputs, 7);
    const HinfNorm modal = norm_hinf(sys);
    ASSERT_EQ(modal.method, HinfMethod::modal_grid);
    const StateSpace general = testing::similarity_transformed(sys, 4);
    const PeakGain dense = linf_norm(general.A(), general.B(), general.C(), general.D());
    EXPECT_NEAR(modal.value / dense.value, 1.0, 1e-8) << inputs << " inputs";
  }
}

// Oracle: closed form. G(s) = 1/(s + 1) + 1/(s + a) − 1/(s + b) with a = 1e-8, b = a(1 + 1e-9):
// the pair is (b − a)/((s + a)(s + b)), so |G| falls from G(0) = 1 + (b − a)/(ab) ≈ 1.1. The
// residues ±1 of the pair bound each grid interval [ω₁, ω₂] by ~2/ω₁ however fine it is (as
// across a pole–zero pair of a closed loop, where hinfsyn of an integrator spent 1.8 s in 200 000
// intervals): on a model this small the search gives it back to the general path, which proves
// the norm at O(n³).
TEST(ModalHinf, CancellingResiduesOfASmallModelGoToTheGeneralPath) {
  const double a = 1e-8, b = a * (1 + 1e-9);
  const Matrix A = Vector((Vector(3) << -1.0, -a, -b).finished()).asDiagonal();
  const StateSpace sys(A, (Matrix(3, 1) << 1.0, 1.0, -1.0).finished(), Matrix::Ones(1, 3),
                       Matrix::Zero(1, 1));
  EXPECT_FALSE(detail::modal_hinf_norm(sys, 1e-10).has_value());
  const HinfNorm norm = norm_hinf(sys);
  EXPECT_NE(norm.method, HinfMethod::modal_grid);
  EXPECT_NEAR(norm.value, 1.0 + (b - a) / (a * b), 1e-6);
  EXPECT_LT(norm.peak_frequency, 1e-6);
}

// Oracle: the contract of norm_hinf. A modal model with one unstable mode (ζ < 0) or a rigid mode
// (ω = 0) has +inf at that mode's frequency, also when its other modes are many.
TEST(ModalHinf, UnstableOrMarginalModeIsInfinite) {
  const StateSpace base = issue_model(40, 3);
  Matrix A = base.A();
  A(11, 11) = -A(11, 11);  // mode 5: ζ → −ζ
  const HinfNorm unstable = norm_hinf(StateSpace(A, base.B(), base.C()));
  EXPECT_EQ(unstable.value, inf);
  EXPECT_EQ(unstable.method, HinfMethod::unstable);
  EXPECT_NEAR(unstable.peak_frequency, std::sqrt(-A(11, 10)), 1e-6 * std::sqrt(-A(11, 10)));
  A = base.A();
  A(11, 10) = 0.0;  // mode 5: ω → 0, a pole at 0
  A(11, 11) = 0.0;
  const HinfNorm rigid = norm_hinf(StateSpace(A, base.B(), base.C()));
  EXPECT_EQ(rigid.value, inf);
  EXPECT_EQ(rigid.peak_frequency, 0.0);
}

}  // namespace
}  // namespace modal_hinf_test
}  // namespace quell
