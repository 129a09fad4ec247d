// The cover of a set of plants by a weighted full block (quell::ucover, MATLAB ucover). Oracles:
// first-order plants whose additive and multiplicative errors are known in closed form, checked
// on the cover's grid and on one ten times denser; the neglected modes of a balanced truncation,
// whose error is bounded by twice the sum of the discarded Hankel singular values (the
// reduction's own bound, a second method); the M–Δ plant rebuilt from its formula G₀ + WΔ,
// G₀(I + WΔ), (I + WΔ)G₀ at a constant Δ.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/reduction/balred.hpp"
#include "quell/robust/ucover.hpp"
#include "quell/robust/upper_lft.hpp"
#include "quell_test/modal_models.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;
using testing::thrown_message;

// The closed forms and the errors of freqresp agree to rounding.
constexpr double kRounding = 1e-12;
// Between the grid's points (200 log-spaced, ~50 per decade, and each resonance's half-power band)
// the envelope may rise above |W|: measured on a grid ten times denser, by at most this fraction
// (measured: first order 2.9e-5; the lightly damped modes none, |W| ≥ 31× their error there).
constexpr double kBetweenPoints = 1e-3;

StateSpace first_order(double a) {
  return StateSpace(Matrix::Constant(1, 1, -a), Matrix::Constant(1, 1, 1.0),
                    Matrix::Constant(1, 1, 1.0), Matrix::Zero(1, 1));
}

const std::vector<double> kPoles = {1.0, 1.5, 3.0, 4.0};
constexpr double kNominalPole = 2.0;

std::vector<StateSpace> first_order_members() {
  std::vector<StateSpace> out;
  for (const double a : kPoles) out.push_back(first_order(a));
  return out;
}

// max over the members of |1/(jω + a) − 1/(jω + a₀)| = |a − a₀| / (|jω + a| |jω + a₀|), and of
// the input multiplicative |(jω + a₀)/(jω + a) − 1| = |a₀ − a| / |jω + a|.
double additive_envelope(double w) {
  double e = 0.0;
  for (const double a : kPoles)
    e = std::max(e, std::abs(a - kNominalPole) /
                        std::sqrt((w * w + a * a) * (w * w + kNominalPole * kNominalPole)));
  return e;
}

double multiplicative_envelope(double w) {
  double e = 0.0;
  for (const double a : kPoles) e = std::max(e, std::abs(a - kNominalPole) / std::hypot(w, a));
  return e;
}

// min over w of |W(jω)| / envelope(ω).
template <class Envelope>
double min_ratio(const StateSpace& W, const Vector& w, Envelope envelope) {
  const FrequencyResponse r = freqresp(W, w);
  double ratio = std::numeric_limits<double>::infinity();
  for (Index k = 0; k < w.size(); ++k)
    ratio = std::min(ratio, std::abs(r.response[std::size_t(k)](0, 0)) / envelope(w(k)));
  return ratio;
}

// Ten times as many log-spaced points over the cover's range.
Vector denser(const Vector& w) {
  return logspace_frequencies(w(0), w(w.size() - 1), 10 * w.size());
}

TEST(Ucover, FirstOrderAdditiveErrorInClosedForm) {
  const UncertaintyCover c = ucover(first_order(kNominalPole), first_order_members(), {.order = 2});
  for (Index k = 0; k < c.frequency.size(); ++k)
    EXPECT_NEAR(c.envelope(k) / additive_envelope(c.frequency(k)), 1.0, kRounding) << k;
  EXPECT_GE(c.min_ratio, 1.0 - kRounding);
  EXPECT_NEAR(c.min_ratio, 1.0, kRounding);
  EXPECT_GE(min_ratio(c.W, c.frequency, additive_envelope), 1.0 - kRounding);
  const double dense = min_ratio(c.W, denser(c.frequency), additive_envelope);
  std::cout << "first-order additive cover: order " << c.W.nx() << ", dense-grid min ratio "
            << dense << ", touches member " << c.worst_member << " at " << c.worst_frequency
            << " rad/s\n";
  EXPECT_GE(dense, 1.0 - kBetweenPoints);
  EXPECT_LE(c.W.nx(), 2);
  // The member that sets the scale has the largest error there: a = 4 (|a − a₀| = 2) at high ω,
  // a = 1 at low ω, as the closed form says.
  const double wk = c.worst_frequency;
  const double a = kPoles[std::size_t(c.worst_member)];
  EXPECT_NEAR(std::abs(a - kNominalPole) /
                  std::sqrt((wk * wk + a * a) * (wk * wk + kNominalPole * kNominalPole)),
              additive_envelope(wk), kRounding * additive_envelope(wk));
}

TEST(Ucover, FirstOrderMultiplicativeErrorInClosedForm) {
  for (const CoverKind kind : {CoverKind::input, CoverKind::output}) {
    const UncertaintyCover c =
        ucover(first_order(kNominalPole), first_order_members(), {.kind = kind, .order = 1});
    for (Index k = 0; k < c.frequency.size(); ++k)
      EXPECT_NEAR(c.envelope(k) / multiplicative_envelope(c.frequency(k)), 1.0, kRounding) << k;
    EXPECT_GE(min_ratio(c.W, c.frequency, multiplicative_envelope), 1.0 - kRounding);
    EXPECT_GE(min_ratio(c.W, denser(c.frequency), multiplicative_envelope), 1.0 - kBetweenPoints);
  }
}

TEST(Ucover, OrderZeroIsThePeakOfTheEnvelope) {
  const UncertaintyCover c = ucover(first_order(kNominalPole), first_order_members(), {.order = 0});
  EXPECT_EQ(c.W.nx(), 0);
  EXPECT_NEAR(c.W.D()(0, 0), c.envelope.maxCoeff(), kRounding * c.envelope.maxCoeff());
}

// Four lightly damped modes (ζ = 5e-5, the thesis's damping), force in and position out.
StateSpace lightly_damped_modes() {
  const Vector b = (Vector(4) << 1.0, 0.8, -0.6, 0.5).finished();
  Matrix B = Matrix::Zero(8, 1), C = Matrix::Zero(1, 8);
  for (Index i = 0; i < 4; ++i) B(2 * i + 1) = C(2 * i) = b(i);
  return testing::modal_model((Vector(4) << 10.0, 31.0, 77.0, 160.0).finished(), 5e-5, B, C);
}

TEST(Ucover, NeglectedModesOfABalancedTruncationBelowTheHankelBound) {
  const StateSpace full = lightly_damped_modes();
  const BalancedReduction reduced =
      balred(full, {.method = ModredMethod::truncate, .order = Index(4)});
  const UncertaintyCover c = ucover(reduced.sys, {full}, {.order = 2});
  const Index points = c.frequency.size();
  // The envelope is σ̄(full − reduced): at its peak (a neglected resonance, in the grid by its
  // half-power band) below 2 Σ of the discarded Hankel singular values.
  Index peak = 0;
  c.envelope.maxCoeff(&peak);
  std::cout << "neglected modes: grid " << points << " points, envelope peak " << c.envelope(peak)
            << " at " << c.frequency(peak) << " rad/s, |W| peak " << c.weight.maxCoeff()
            << " touching at " << c.worst_frequency << " rad/s, Hankel bound "
            << reduced.error_bound << "\n";
  EXPECT_LE(c.envelope.maxCoeff(), reduced.error_bound);
  // The peak is at a discarded mode's resonance, 77 rad/s, where that mode alone is b²/(2ζω²) =
  // 0.607 (160 rad/s: 0.098; the other modes add < 1e-3 there), sampled within ζ² of its
  // maximum: the dense grid finds no larger error.
  EXPECT_NEAR(c.envelope(peak) / (0.36 / (2.0 * 5e-5 * 77.0 * 77.0)), 1.0, 1e-2);
  EXPECT_NEAR(c.frequency(peak), 77.0, 2.0 * 5e-5 * 77.0);
  const Matrix dense_error = cover_errors(reduced.sys, {full}, c.kind, denser(c.frequency));
  EXPECT_LE(dense_error.maxCoeff(), c.envelope.maxCoeff() * (1.0 + kBetweenPoints));
  const Vector dense = denser(c.frequency);
  const FrequencyResponse r = freqresp(c.W, dense);
  double ratio = std::numeric_limits<double>::infinity();
  for (Index k = 0; k < dense.size(); ++k)
    ratio = std::min(ratio, std::abs(r.response[std::size_t(k)](0, 0)) / dense_error(0, k));
  std::cout << "neglected modes: dense-grid min ratio " << ratio << "\n";
  EXPECT_GE(ratio, 1.0 - kBetweenPoints);
  // The constant cover (order 0) is the envelope's peak: |W| itself below the Hankel bound.
  const UncertaintyCover constant = ucover(reduced.sys, {full}, {.order = 0});
  EXPECT_LE(constant.weight.maxCoeff(), reduced.error_bound);
}

// A 2×2 nominal and a member for the M–Δ plant.
StateSpace two_by_two(double shift) {
  Matrix A(2, 2), B(2, 2), C(2, 2), D(2, 2);
  A << -1.0 - shift, 0.5, -0.3, -2.0;
  B << 1.0, 0.2, 0.0, 1.0;
  C << 1.0, 0.0, 0.4, 1.0;
  D << 0.1, 0.0, 0.0, 0.2;
  return StateSpace(A, B, C, D);
}

TEST(Ucover, CoverPlantIsTheNominalPerturbedByTheWeightedBlock) {
  const StateSpace G0 = two_by_two(0.0);
  Matrix Delta(2, 2);
  Delta << 0.3, -0.5, 0.2, 0.7;
  const Vector w = (Vector(3) << 0.0, 0.7, 5.0).finished();
  for (const CoverKind kind : {CoverKind::additive, CoverKind::input, CoverKind::output}) {
    const UncertaintyCover c = ucover(G0, {two_by_two(0.5)}, {.kind = kind, .order = 1});
    const CoverPlant m = cover_plant(G0, c);
    ASSERT_EQ(m.blocks.size(), 1u);
    EXPECT_EQ(to_string(m.blocks), "2,2");
    const FrequencyResponse got = freqresp(upper_lft(m.P, Delta), w);
    const FrequencyResponse g0 = freqresp(G0, w), wk = freqresp(c.W, w);
    for (Index k = 0; k < w.size(); ++k) {
      const ComplexMatrix& G = g0.response[std::size_t(k)];
      const ComplexMatrix WD = wk.response[std::size_t(k)](0, 0) * Delta.cast<Complex>();
      const ComplexMatrix I = ComplexMatrix::Identity(2, 2);
      const ComplexMatrix expected = kind == CoverKind::additive ? ComplexMatrix(G + WD)
                                     : kind == CoverKind::input  ? ComplexMatrix(G * (I + WD))
                                                                 : ComplexMatrix((I + WD) * G);
      EXPECT_LE((got.response[std::size_t(k)] - expected).norm(), kRounding * expected.norm())
          << to_string(kind) << " at " << w(k);
    }
  }
}

TEST(Ucover, BadInputsNamedOnce) {
  const StateSpace G0 = first_order(kNominalPole);
  EXPECT_EQ(thrown_message<InvalidArgument>([&] { ucover(G0, {two_by_two(0.0)}); }),
            "ucover: member 0 has 2 inputs and 2 outputs but the nominal 1 and 1 (expected the "
            "same)");
  EXPECT_EQ(thrown_message<InvalidArgument>([&] { ucover(G0, {first_order(1.0)}, {.order = -1}); }),
            "ucover: order is -1 (expected ≥ 0)");
  EXPECT_EQ(thrown_message<InvalidArgument>([&] { ucover(G0, {}); }),
            "ucover: no members (expected at least one plant to cover)");
  // s/(s + 2) has a zero at s = 0: G₀(j0) = 0 has no inverse.
  const StateSpace zero_at_dc(Matrix::Constant(1, 1, -2.0), Matrix::Constant(1, 1, 1.0),
                              Matrix::Constant(1, 1, -2.0), Matrix::Constant(1, 1, 1.0));
  const Vector w = (Vector(3) << 0.0, 1.0, 10.0).finished();
  EXPECT_EQ(thrown_message<InvalidArgument>([&] {
              ucover(zero_at_dc, {first_order(1.0)},
                     {.kind = CoverKind::input, .order = 1, .frequencies = w});
            }),
            "ucover: the nominal is not invertible at 0 rad/s (σ_min/σ̄ = 0 ≤ 1e-10): no input "
            "multiplicative cover there (use --kind additive or other frequencies)");
  EXPECT_EQ(thrown_message<InvalidArgument>([] { parse_cover_kind("relative"); }),
            "ucover: kind 'relative' (expected additive, input or output)");
}

}  // namespace
}  // namespace quell
