// The thesis 5-DOF arm (Appendix M, fivedof_modes.csv) under issue 19's uncertainty
// (quell_test/five_dof_uncertain.hpp): an end-effector payload of 0–2 kg, the frequencies ±5 %
// and damping 5e-5…0.02 of modes 3 and 4, a loop delay up to 2 ms. Oracles: the delay cover
// against |e^{−jωθ} − 1| by hand (Skogestad & Postlethwaite 2005, §7.4); the LFT against the
// rebuilt modal model's direct frequency response; today's two H∞ designs (thesis_designs.hpp)
// by the closed-loop poles of the full 58-state plant at each parameter and delay (Padé), μ's
// certified delay below the poles', and Monte Carlo (seeded) as the second oracle of a margin.
// The numbers printed are those of docs/robust.md "5-DOF arm".
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/delay.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/delay_cover.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/upper_lft.hpp"
#include "quell_test/five_dof_uncertain.hpp"
#include "quell_test/thesis_designs.hpp"
#include "quell_test/uncertain_loops.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace five_dof_robust_test {
namespace {

using Index = Eigen::Index;
const testing::FiveDofUncertainty& kUncertainty = testing::kFiveDofUncertainty;

using testing::control_channels;
using testing::negated;

constexpr double kTau = testing::kFiveDofMaxDelay;

// The cover's oracle: |e^{−jωθ} − 1| = 2|sin(ωθ/2)| by hand, its maximum over θ ∈ [0, τ]
// 2 sin(min(ωτ, π)/2), on 10⁵ log-spaced points of ωτ ∈ [10⁻⁴, 10⁴]; the delays θ = τ/4, τ/2, τ
// themselves; W(0) = 0; the cover touches the envelope (it is the least first-order gain: within
// 10⁻⁵ of it at its closest) and exceeds it by at most kDelayCoverGain.
TEST(FiveDofRobust, DelayCoverBoundsEveryDelayUpToTheMaximum) {
  const StateSpace W = delay_cover(kTau);
  const Vector w = logspace_frequencies(1e-4 / kTau, 1e4 / kTau, 100000);
  const FrequencyResponse r = freqresp(W, w);
  double closest = std::numeric_limits<double>::infinity(), widest = 0.0;
  for (Index k = 0; k < w.size(); ++k) {
    const double cover = std::abs(r.response[std::size_t(k)](0, 0));
    const double envelope = 2.0 * std::sin(std::min(w(k) * kTau, M_PI) / 2.0);
    ASSERT_GE(cover, envelope) << w(k) << " rad/s";
    for (const double theta : {0.25 * kTau, 0.5 * kTau, kTau})
      ASSERT_GE(cover, std::abs(std::exp(Complex(0.0, -w(k) * theta)) - 1.0)) << w(k);
    closest = std::min(closest, cover / envelope);
    widest = std::max(widest, cover / envelope);
  }
  EXPECT_LT(closest, 1.0 + 1e-5);
  EXPECT_LE(widest, kDelayCoverGain * (1.0 + 1e-9));
  EXPECT_EQ(freqresp(W, Vector::Zero(1)).response[0](0, 0), Complex(0.0, 0.0));
  for (const double bad : {0.0, -1e-3, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_NE(testing::thrown_message<InvalidArgument>([&] {
                delay_cover(bad);
              }).find("expected a finite delay > 0"),
              std::string::npos);
}

// The direct frequency response of the rebuilt arm (30 modes, mode 1 kept):
// (dof3 − dof1 row) (K(p) − ω² M(p) + jω C(p))⁻¹ F with M = I + m φφᵀ, K = diag(ω²) and
// C = diag(2ζω) with the sampled entries (no state space, no LFT).
ComplexMatrix rebuilt_response(const SecondOrderSystem& arm, const Matrix& phi,
                               const testing::FiveDofUncertainty& u, const std::vector<double>& p,
                               double w) {
  Matrix M = Matrix(arm.M), C = Matrix(arm.C), K = Matrix(arm.K);
  std::size_t at = 0;
  if (u.payload) M += p[at++] * phi.transpose() * phi;
  for (const Index mode : u.frequency_modes) K(mode - 1, mode - 1) = p[at++];
  for (const Index mode : u.damping_modes)
    C(mode - 1, mode - 1) = 2.0 * p[at++] * std::sqrt(arm.K.coeff(mode - 1, mode - 1));
  const Complex jw(0.0, w);
  const ComplexMatrix dynamic =
      K.cast<Complex>() + jw * C.cast<Complex>() + (jw * jw) * M.cast<Complex>();
  return arm.Cd.cast<Complex>() * dynamic.partialPivLu().solve(arm.F.cast<Complex>());
}

TEST(FiveDofRobust, LftEqualsTheRebuiltModalModel) {
  const testing::FiveDofUncertainty u = kUncertainty;
  const UncertainModel model = testing::uncertain_five_dof(testing::kFiveDofAllModes, u);
  ASSERT_EQ(model.P.nx(), 58);  // mode 1's two states removed exactly
  const SecondOrderSystem arm = testing::five_dof_relative(testing::kFiveDofAllModes);
  const Matrix phi = testing::five_dof_second_order(testing::kFiveDofAllModes, {"tip=dof3"}).Cd;
  std::vector<std::vector<double>> samples = usample(model, 5, 11);
  std::vector<double> upper, lower;
  for (const UncertainParameter& q : model.parameters)
    upper.push_back(q.upper), lower.push_back(q.lower);
  samples.push_back(upper);
  samples.push_back(lower);
  const Vector w = logspace_frequencies(0.1, 1e4, 80);
  for (const std::vector<double>& p : samples) {
    const FrequencyResponse a = freqresp(instantiate(model, p), w);
    for (Index k = 0; k < w.size(); ++k) {
      const ComplexMatrix b = rebuilt_response(arm, phi, u, p, w(k));
      EXPECT_LE((a.response[std::size_t(k)] - b).norm(), 1e-9 * b.norm())
          << "payload " << p[0] << " kg, " << w(k) << " rad/s";
    }
  }
}

constexpr int kSamples = 200;
// The certified margin of mode 4's frequency against the poles' (docs/robust.md).
constexpr double kCertifiedShare = 0.99;
// The destabilizing size found at the crossing against the poles' bisection (measured 4e-5).
constexpr double kCrossingShare = 1e-3;
constexpr std::uint64_t kSeed = 2026;
constexpr int kPade = 6;  // order of the Padé factor of a delay in the loops checked by poles

// Each parameter alone from its nominal value to each end of its range, and the delay from 0 to
// 50 ms: the first unstable value (bisection of the loop's poles), NaN where the end is stable.
struct Scan {
  std::vector<double> below, above;  // per parameter
  double delay = 0.0;                // s
};

Scan scan(const UncertainModel& arm, const StateSpace& K) {
  Scan r;
  const std::vector<double> nominal = testing::nominal_values(arm);
  r.below.assign(nominal.size(), std::numeric_limits<double>::quiet_NaN());
  r.above = r.below;
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    const auto loop = [&](double value) {
      std::vector<double> v = nominal;
      v[i] = value;
      return testing::loop_at(arm, K, v);
    };
    for (const bool up : {false, true}) {
      const double end = up ? arm.parameters[i].upper : arm.parameters[i].lower;
      const double found = end == nominal[i] || stability(loop(end)) == Stability::stable
                               ? std::numeric_limits<double>::quiet_NaN()
                               : testing::destabilizing_value(loop, nominal[i], end);
      (up ? r.above : r.below)[i] = found;
    }
  }
  r.delay = testing::destabilizing_value(
      [&](double theta) { return testing::loop_at(arm, K, nominal, theta, kPade); }, 0.0, 0.05);
  return r;
}

void print(const UncertainModel& arm, const Scan& s) {
  for (std::size_t i = 0; i < arm.parameters.size(); ++i)
    std::cout << "  " << arm.parameters[i].name << " (nominal " << arm.parameters[i].nominal
              << "): unstable below " << s.below[i] << ", above " << s.above[i] << "\n";
  std::cout << "  delay: unstable from " << 1e3 * s.delay << " ms (Pade " << kPade << ")\n";
}

// The μ margin of the delay alone: the largest τ whose cover keeps μ's upper bound below 1
// (robstab's lower margin ≥ 1), by bisection on τ; a guaranteed delay, below the true one.
double mu_delay_margin(const StateSpace& G, const StateSpace& K) {
  const BlockStructure blocks = parse_block_structure("2,0");
  // A cover whose μ bounds fail (mu_scaled_bound throws "D_r² is not positive definite" on the
  // full-plant design's loop) certifies nothing.
  const auto certified = [&](double tau) {
    try {
      return robstab(lft(testing::with_moment_delay({.P = G}, tau).P, K), blocks).lower >= 1.0;
    } catch (const Error&) {
      return false;
    }
  };
  double good = 0.0, bad = 2.0 * kTau;
  while (bad - good > 1e-2 * bad) (certified(0.5 * (good + bad)) ? good : bad) = 0.5 * (good + bad);
  return good;
}

// Today's two designs (docs/hinf-designs.md) on the full 58-state plant with the ranges:
// each parameter and the delay scanned alone (poles), the delay certified by μ below the true
// one, and Monte Carlo over the whole box.
// certify_delay: also μ's delay margin (robstab of 122-state loops for the full-plant design:
// too slow for a test).
void analyse(const testing::ThesisDesign& design, bool certify_delay) {
  const UncertainModel arm = testing::uncertain_five_dof(testing::kFiveDofAllModes, kUncertainty);
  const UncertainModel loop_arm = control_channels(arm);
  const StateSpace& K = design.controller;
  ASSERT_EQ(stability(testing::loop_at(loop_arm, K, testing::nominal_values(arm))),
            Stability::stable);
  const Scan s = scan(loop_arm, K);
  std::cout << design.name << " (" << K.nx() << " states):\n";
  print(arm, s);
  EXPECT_LT(s.above[0], testing::kFiveDofPayload);  // the payload range destabilizes it
  EXPECT_LT(s.delay, kTau);                         // and so does the delay
  if (certify_delay) {
    const StateSpace G =
        upper_lft(loop_arm.P, perturbation(loop_arm, testing::nominal_values(arm)));
    const double mu_delay = mu_delay_margin(G, K);
    std::cout << "  delay certified by mu (cover): " << 1e3 * mu_delay << " ms\n";
    EXPECT_LE(mu_delay, s.delay);  // the cover is conservative, never optimistic
  }
  const MonteCarloResult mc =
      monte_carlo(loop_arm, negated(K), {.samples = kSamples, .seed = kSeed});
  const int with_delay = testing::stable_with_delay(loop_arm, K, kSamples, kSeed, kTau);
  std::cout << "  Monte Carlo: " << mc.stable_count << "/" << kSamples << " stable, " << with_delay
            << "/" << kSamples << " with a delay in [0, 2 ms]\n";
  EXPECT_LT(mc.stable_count, kSamples / 10);
  EXPECT_LE(with_delay, mc.stable_count + kSamples / 50);
}

TEST(FiveDofRobust, RollOffDesignIsNotRobustToThePayloadOrTheDelay) {
  analyse(testing::five_dof_hinf(false), true);
}

TEST(FiveDofRobust, FullPlantDesignIsNotRobustToAnyParameter) {
  analyse(testing::five_dof_full_plant_hinf(), false);
}

// Mode 4's frequency ±5 % alone, the parameter that destabilizes the roll-off design inside its
// range (the nominal is stable). Its true margin is the bisection of the loop's poles on each
// side of the nominal n, as a level of the ranges grown about it: (p⁺ − n)/(u − n) and
// (n − p⁻)/(n − l); Monte Carlo agrees with it: no sample inside 0.99× the margin (the ranges
// grown about the nominal) destabilizes, and the stable fraction over the range is the length
// of the stable interval, within 4 standard deviations of a binomial. robstab on a grid
// overestimates this margin (printed, docs/robust.md): μ of one real parameter is nonzero only
// at the frequency where the pole crosses the axis, a spike that a grid of ω steps over.
// The margin certified over every frequency (RobstabOptions::certify) is at most the poles' and
// within 1 % of it, and the upper margin searched where the certificate failed hardest is the
// crossing's.
TEST(FiveDofRobust, RollOffMarginOfModeFourByPolesAgreesWithMonteCarlo) {
  const UncertainModel arm = control_channels(testing::uncertain_five_dof(
      testing::kFiveDofAllModes, {.payload = false, .frequency_modes = {4}}));
  const StateSpace& K = testing::five_dof_hinf(false).controller;
  const UncertainParameter& w4 = arm.parameters[0];
  const auto loop = [&](double v) { return testing::loop_at(arm, K, {v}); };
  ASSERT_EQ(stability(loop(w4.nominal)), Stability::stable);
  const double above = testing::destabilizing_value(loop, w4.nominal, w4.upper);
  const double below = testing::destabilizing_value(loop, w4.nominal, w4.lower);
  const double up = (above - w4.nominal) / (w4.upper - w4.nominal);
  const double down = (w4.nominal - below) / (w4.nominal - w4.lower);
  const double margin = std::min(up, down);
  const PhysicalRobustStability r =
      robstab(arm, negated(K), {.frequencies = testing::modal_grid(loop(w4.nominal))});
  const auto start = std::chrono::steady_clock::now();
  const PhysicalRobustStability coarse = robstab(arm, negated(K), {.certify = true});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "roll-off, w4 +-5 %: unstable from w4^2 " << above << " (level " << up
            << ") and below " << below << " (level " << down << "): margin " << margin
            << "; robstab [" << r.margin.lower << ", " << r.margin.upper << "] on the modal grid, ["
            << coarse.margin.lower << ", " << coarse.margin.upper << "] on its default grid\n";
  // Beside the grid: the margin certified over every frequency, below the poles' margin.
  ASSERT_TRUE(coarse.margin.certified.has_value());
  const CertifiedMargin& c = *coarse.margin.certified;
  std::cout << "  certified over all frequencies: " << c.lower << " (" << c.intervals
            << " intervals, worst [" << c.worst_from << ", " << c.worst_to << "] rad/s), robstab "
            << seconds << " s\n";
  EXPECT_TRUE(std::isinf(c.frequency_covered));
  EXPECT_LE(c.lower, margin);
  EXPECT_GE(c.lower, kCertifiedShare * margin);
  EXPECT_NEAR(coarse.margin.upper / margin, 1.0, kCrossingShare);
  const MonteCarloResult inside =
      monte_carlo(arm, negated(K), {.samples = kSamples, .seed = kSeed, .scale = 0.99 * margin});
  const MonteCarloResult ranges =
      monte_carlo(arm, negated(K), {.samples = kSamples, .seed = kSeed});
  std::cout << "  Monte Carlo: " << inside.stable_count << "/" << kSamples
            << " inside 0.99 x the margin, " << ranges.stable_count << "/" << kSamples
            << " over +-5 %\n";
  EXPECT_EQ(inside.stable_count, kSamples);
  const double p = (above - below) / (w4.upper - w4.lower);  // the stable interval's share
  EXPECT_NEAR(ranges.stable_fraction(), p, 4.0 * std::sqrt(p * (1 - p) / kSamples));
}

}  // namespace
}  // namespace five_dof_robust_test
}  // namespace quell
