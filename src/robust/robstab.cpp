// Robust stability margins from μ over frequency (Packard & Doyle, Automatica 29, 1993, §10;
// Zhou, Doyle & Glover, "Robust and Optimal Control", 1996, Theorem 11.8: M–Δ is stable for all
// stable Δ with ‖Δ‖∞ < 1/β iff sup_ω μ(M(jω)) ≤ β), and their check by the poles of the loop
// closed with the destabilizing perturbation found by the lower bound. The peak over all
// frequencies is certified by mu_interval_bound (Ferreres & Biannic, Int. J. Control 74, 2001).
#include "quell/robust/robstab.hpp"

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/upper_lft.hpp"
#include "robust/negative_feedback_loop.hpp"

namespace quell {
namespace {

constexpr Eigen::Index kDefaultPoints = 200;
// The crossing of one real scalar is looked for this many widths of the failing interval on
// each side of it (the interval that failed at its tight width may end just short of it).
constexpr double kCrossingReach = 4.0;
constexpr int kCrossingIterations = 100;

Complex response_at(const StateSpace& M, double w) {
  return freqresp(M, Vector::Constant(1, w)).response[0](0, 0);
}

// A destabilizing Δ of norm 1/mu at ω, kept if it is smaller than the one the margin has.
void keep_if_smaller(double mu, double w, Matrix Delta, RobustStabilityMargin& margin) {
  if (mu <= 0.0 || 1.0 / mu >= margin.upper) return;
  margin.upper = 1.0 / mu;
  margin.critical_frequency = w;
  margin.Delta = std::move(Delta);
}

// One real scalar δ (1×1): I − M(jω)δ is singular iff M(jω) is real, at δ = 1/M(jω). The
// crossing is a sign change of Im M(jω) near [from, to], solved by TOMS 748 (Alefeld, Potra &
// Shi, ACM TOMS 21, 1995); μ there is |M(jω)| exactly. False if Im M keeps its sign.
bool real_scalar_crossing(const StateSpace& M, double from, double to,
                          RobustStabilityMargin& margin) {
  const double width = to - from;
  const double a = std::max(0.0, from - kCrossingReach * width), b = to + kCrossingReach * width;
  const auto imag = [&](double w) { return response_at(M, w).imag(); };
  const double fa = imag(a), fb = imag(b);
  if (!(fa * fb <= 0.0)) return false;
  std::uintmax_t iterations = kCrossingIterations;
  const auto [lo, hi] = boost::math::tools::toms748_solve(
      imag, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(52), iterations);
  const double w = 0.5 * (lo + hi);
  const double m = response_at(M, w).real();
  if (m != 0.0) keep_if_smaller(std::abs(m), w, Matrix::Constant(1, 1, 1.0 / m), margin);
  return true;
}

// The lower bound where the certificate failed hardest (the spike of a real parameter that the
// grid steps over): the crossing for one real scalar, else the power iteration at the centre.
void lower_bound_at_the_failure(const StateSpace& M, const BlockStructure& blocks,
                                const RobstabOptions& options, RobustStabilityMargin& margin) {
  const CertifiedMargin& c = *margin.certified;
  if (c.worst_to <= 0.0 || !std::isfinite(c.worst_to)) return;
  const bool real_scalar =
      blocks.size() == 1 && blocks[0].kind == BlockKind::repeated_real && blocks[0].rows == 1;
  if (real_scalar && real_scalar_crossing(M, c.worst_from, c.worst_to, margin)) return;
  const double w = 0.5 * (c.worst_from + c.worst_to);
  const MussvResult at =
      mussv(freqresp(M, Vector::Constant(1, w)).response[0], blocks, options.mussv.mussv);
  keep_if_smaller(at.lower, w, at.Delta.real(), margin);
}

CertifiedMargin certified_margin(const StateSpace& M, const BlockStructure& blocks,
                                 const RobstabOptions& options, double grid_peak) {
  MuIntervalOptions interval = options.interval;
  interval.start = grid_peak;
  const MuIntervalCertificate c = mu_interval_bound(M, blocks, interval);
  const double inf = std::numeric_limits<double>::infinity();
  return {.lower = !c.complete()   ? 0.0
                   : c.bound > 0.0 ? 1.0 / c.bound
                                   : inf,
          .intervals = c.intervals,
          .frequency_covered = c.certified_to,
          .worst_from = c.worst_from,
          .worst_to = c.worst_to};
}

}  // namespace

RobustStabilityMargin robstab(const StateSpace& M, const BlockStructure& blocks,
                              const RobstabOptions& options) {
  check_block_structure(blocks, M.ny(), M.nu(), "robstab: M");
  require(stability(M) == Stability::stable,
          "robstab: the nominal loop M is {} (expected stable: Δ = 0 must be stable)",
          to_string(stability(M)));
  Vector w = options.frequencies;
  if (w.size() == 0) {
    const Vector grid = default_frequencies(M, kDefaultPoints);
    w.resize(grid.size() + 1);
    w << 0.0, grid;  // ω = 0: a real pole crossing through the origin
  }
  RobustStabilityMargin margin;
  margin.mu = mussv_frequency(M, blocks, w, options.mussv);
  const double inf = std::numeric_limits<double>::infinity();
  margin.lower = margin.mu.peak_upper > 0.0 ? 1.0 / margin.mu.peak_upper : inf;
  margin.upper = margin.mu.peak_lower > 0.0 ? 1.0 / margin.mu.peak_lower : inf;
  if (margin.mu.peak_lower > 0.0) {
    margin.critical_frequency = margin.mu.peak_lower_frequency;
    margin.Delta = margin.mu.worst.Delta.real();
  }
  if (options.certify) {
    margin.certified = certified_margin(M, blocks, options, margin.mu.peak_upper);
    lower_bound_at_the_failure(M, blocks, options, margin);
  }
  return margin;
}

PhysicalRobustStability robstab(const UncertainModel& plant, const StateSpace& K,
                                const RobstabOptions& options) {
  const Eigen::Index R = plant.perturbation_size();
  const Eigen::Index ny = plant.P.ny() - R, nu = plant.P.nu() - R;
  require(K.nu() >= 1 && K.ny() >= 1 && K.nu() <= ny && K.ny() <= nu,
          "robstab: K has {} inputs and {} outputs, the plant {} outputs and {} inputs (expected "
          "K: y -> u, at most as many and at least one of each)",
          K.nu(), K.ny(), ny, nu);
  // Δ's channels of the loop: the plant's inputs and outputs that K leaves (a channel d → e)
  // play no part in its stability.
  std::vector<Eigen::Index> delta(static_cast<std::size_t>(R));
  std::iota(delta.begin(), delta.end(), Eigen::Index(0));
  const StateSpace M = subsystem(robust_detail::negative_feedback_loop(plant.P, K), delta, delta);
  PhysicalRobustStability result{.margin = robstab(M, plant.blocks(), options)};
  if (result.margin.Delta.size() == 0) return result;
  Eigen::Index at = 0;
  for (std::size_t i = 0; i < plant.parameters.size(); ++i) {
    result.destabilizing.push_back(plant.parameters[i].value(result.margin.Delta(at, at)));
    at += plant.repetitions[i];
  }
  result.poles =
      poles(robust_detail::negative_feedback_loop(upper_lft(plant.P, result.margin.Delta), K));
  const Complex critical(0.0, result.margin.critical_frequency);
  Eigen::Index nearest = 0;
  (result.poles.array() - critical).abs().minCoeff(&nearest);
  result.critical_pole = result.poles(nearest);
  const double scale = std::max(result.margin.critical_frequency, poles(M).cwiseAbs().minCoeff());
  result.axis_distance = std::abs(result.critical_pole - critical) / scale;
  return result;
}

}  // namespace quell
