// μ over frequency against closed forms and a second method: for a diagonal M(s) and diagonal
// complex scalars μ(M(jω)) = max|gᵢ(jω)| at every frequency, peaking at the resonance peak of
// the largest SDOF term (closed form); one full block gives σ̄(M(jω)), whose peak is the H∞
// norm (quell::norm_hinf, a different algorithm).
#include <gtest/gtest.h>

#include <cmath>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/base/error.hpp"
#include "quell/robust/mussv_frequency.hpp"
#include "quell_test/modal_models.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

// mussv's tolerances (AB13MD's threshold, the power iteration's rounding); the refined peak:
// golden section to a bracket of 1e-4·ω on a peak of half-width ζω, ζ = 0.05, leaves the
// value within (1e-4/ζ)²/2 ≈ 2e-6 relative of the maximum.
constexpr double kUpperTolerance = 1e-5;
constexpr double kGridLowerTolerance = 1e-9;
constexpr double kPeakTolerance = 1e-5;

struct Sdof {
  double gain, omega, zeta;
  // |g| at its resonance ω√(1 − 2ζ²): k / (2ζ√(1 − ζ²) ω²).
  double peak() const { return gain / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta) * omega * omega); }
};

// diag(g₁, g₂), gᵢ = kᵢ / (s² + 2ζᵢωᵢ s + ωᵢ²), in modal form (A block diagonal).
StateSpace diagonal_sdofs(const Sdof& a, const Sdof& b) {
  Matrix A = Matrix::Zero(4, 4), B = Matrix::Zero(4, 2), C = Matrix::Zero(2, 4);
  const Sdof modes[] = {a, b};
  for (int i = 0; i < 2; ++i) {
    A(2 * i, 2 * i + 1) = 1.0;
    A(2 * i + 1, 2 * i) = -modes[i].omega * modes[i].omega;
    A(2 * i + 1, 2 * i + 1) = -2.0 * modes[i].zeta * modes[i].omega;
    B(2 * i + 1, i) = 1.0;
    C(i, 2 * i) = modes[i].gain;
  }
  return StateSpace(A, B, C, Matrix::Zero(2, 2));
}

TEST(MussvFrequency, DiagonalModelIsTheLargestGainAtEveryFrequency) {
  const Sdof first{.gain = 2.0, .omega = 3.0, .zeta = 0.05};
  const Sdof second{.gain = 30.0, .omega = 10.0, .zeta = 0.05};
  const StateSpace M = diagonal_sdofs(first, second);
  const Vector w = logspace_frequencies(0.1, 100.0, 60);
  const MussvFrequencyResult r =
      mussv_frequency(M, parse_block_structure("1,1;1,1"), w, {.lower_everywhere = true});
  ASSERT_GT(r.frequency.size(), w.size());  // the refinement added points
  const FrequencyResponse g = freqresp(M, r.frequency);
  for (Eigen::Index k = 0; k < r.frequency.size(); ++k) {
    const double exact = g.response[k].diagonal().cwiseAbs().maxCoeff();
    EXPECT_NEAR(r.upper(k) / exact, 1.0, kUpperTolerance) << r.frequency(k);
    EXPECT_NEAR(r.lower(k) / exact, 1.0, kGridLowerTolerance) << r.frequency(k);
  }
  const double peak = std::max(first.peak(), second.peak());  // the second: 3.0038
  EXPECT_NEAR(r.peak_upper / peak, 1.0, kPeakTolerance + kUpperTolerance);
  EXPECT_NEAR(r.peak_lower / peak, 1.0, kPeakTolerance);
  EXPECT_NEAR(r.peak_lower_frequency / (second.omega * std::sqrt(1 - 2 * 0.05 * 0.05)), 1.0, 1e-3);
  EXPECT_NEAR(r.gap(), 1.0, kUpperTolerance + kPeakTolerance);
  EXPECT_NEAR(r.worst.lower, r.peak_lower, 0.0);
}

// Second method: one full 2×2 block, peak μ = ‖M‖∞ by quell::norm_hinf (level sets / modal
// certified search) on a coupled modal model.
TEST(MussvFrequency, FullBlockPeakIsTheHinfNorm) {
  StateSpace M = diagonal_sdofs({.gain = 1.0, .omega = 2.0, .zeta = 0.05},
                                {.gain = 5.0, .omega = 7.0, .zeta = 0.05});
  Matrix C = M.C();
  C(0, 2) = 3.0;  // output 1 sees both modes
  C(1, 0) = -0.5;
  M = StateSpace(M.A(), M.B(), C, M.D());
  const MussvFrequencyResult r =
      mussv_frequency(M, parse_block_structure("2,2"), logspace_frequencies(0.1, 100.0, 80));
  const double hinf = norm_hinf(M, 1e-10).value;
  EXPECT_NEAR(r.peak_upper / hinf, 1.0, kPeakTolerance + kUpperTolerance);
  EXPECT_NEAR(r.peak_lower / hinf, 1.0, kPeakTolerance);
}

// Second path: the lower bound at every frequency. Skipping the frequencies whose upper bound is
// below the best lower bound cannot change the peak bounds (lower ≤ μ ≤ upper there), so on
// seeded thesis-like loops with complex, real and mixed blocks both give the same peaks.
TEST(MussvFrequency, LowerBoundOnlyAboveTheEnvelopeKeepsThePeaks) {
  for (const char* structure : {"1,1;1,1;1,1;1,1", "-1,0;-1,0;-1,0;-1,0", "2,0;-2,0;1,1;1,1"}) {
    const BlockStructure blocks = parse_block_structure(structure);
    const StateSpace M =
        testing::thesis_like_model(20, perturbation_rows(blocks), perturbation_cols(blocks));
    const Vector w = logspace_frequencies(10.0, 1e5, 40);
    const MussvFrequencyResult skipped = mussv_frequency(M, blocks, w);
    const MussvFrequencyResult every = mussv_frequency(M, blocks, w, {.lower_everywhere = true});
    EXPECT_EQ(skipped.peak_lower, every.peak_lower) << structure;
    EXPECT_EQ(skipped.peak_lower_frequency, every.peak_lower_frequency) << structure;
    EXPECT_NEAR(skipped.peak_upper / every.peak_upper, 1.0, 1e-6) << structure;
    EXPECT_GT(skipped.peak_lower, 0.0) << structure;
    EXPECT_TRUE((skipped.lower.array() <= skipped.upper.array() * (1 + 1e-6)).all()) << structure;
    // The skip happened: some frequency has no lower bound computed.
    EXPECT_LT((skipped.lower.array() > 0.0).count(), (every.lower.array() > 0.0).count())
        << structure;
  }
}

TEST(MussvFrequency, BadInputIsOneClearMessage) {
  const StateSpace M = diagonal_sdofs({1.0, 1.0, 0.1}, {1.0, 2.0, 0.1});
  const BlockStructure blocks = parse_block_structure("1,1;1,1");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { mussv_frequency(M, parse_block_structure("3,0"), Vector::Ones(1)); }),
            "mussv_frequency: M is 2x2 but the block structure '3,0' needs 3x3 (the sum of the "
            "blocks' columns × the sum of their rows)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { mussv_frequency(M, blocks, Vector()); }),
            "mussv_frequency: no frequencies (expected at least one)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { mussv_frequency(M, blocks, Vector::LinSpaced(3, 2.0, 1.0)); }),
            "mussv_frequency: frequencies must be ascending, w[1] = 1.5 after w[0] = 2");
}

}  // namespace
}  // namespace quell
