// Robust stability margins from μ over frequency (Packard & Doyle, Automatica 29, 1993, §10;
// Zhou, Doyle & Glover, "Robust and Optimal Control", 1996, Theorem 11.8: M–Δ is stable for all
// stable Δ with ‖Δ‖∞ < 1/β iff sup_ω μ(M(jω)) ≤ β), and their check by the poles of the loop
// closed with the destabilizing perturbation found by the lower bound. The peak over all
// frequencies is certified by mu_interval_bound (Ferreres & Biannic, Int. J. Control 74, 2001).
//
// The ranges of an uncertain model grow about the nominals (MATLAB robstab: "the factor by which
// the uncertainty ranges can grow"): level k is the box pᵢ ∈ [nᵢ − k(nᵢ − lᵢ), nᵢ + k(uᵢ − nᵢ)],
// in the LFT's δ (about the centres, δₙ the nominal's) δᵢ ∈ (1 − k)δₙᵢ + k·[−1, 1], i.e.
// Δ = (1 − k)Δₙ + Δ'' with ‖Δ''‖ ≤ k. When every δₙ is 0 this is M–Δ scaled by k: one sweep,
// margin 1/μ-peak. Otherwise the loop is re-centred exactly at the box's centre,
// M_k = M closed by w = (1 − k)Δₙ z + v (a star product of M with [[(1 − k)Δₙ, I], [I, 0]]), and
// the box is robustly stable iff M_k is stable and sup_ω μ(M_k) ≤ 1/k (the theorem above for
// M_k–Δ''). Each sweep of an M_k (one loop of M's size) certifies the box of radius
// robstab(M_k).lower about its centre, so every level whose box lies inside it: the lower bound
// is the largest level so certified, found by trying each next level just above the last one
// certified (one step where that level does not depend on k, as for one parameter) or the
// bracket's midpoint where that does not halve it; the upper bound is the least level of the
// destabilizing Δ = (1 − k)Δₙ + Δ'' the sweeps found (else a bisection on
// "robstab(M_k).upper ≤ k", whose Δ'' lies inside the box). MATLAB instead normalizes a skewed
// range by a nonlinear map valid only within limits (its getLimits: "the smallest destabilizing
// perturbation ... may be out of the reach of the specified ureal model"), which has no room on
// the side of a nominal at the range's end; the boxes here are affine in p at any nominal. A
// loop delay's complex block is centred at its nominal (no delay, Δ = 0) and scales with the
// level as the ranges do.
#include "quell/robust/robstab.hpp"

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "robust/destabilizing_values.hpp"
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

// The destabilizing Δ of a margin, complex on complex blocks (a delay's): the grid's worst Δ where
// the margin's is that one, else the margin's own (real: from the certificate's crossing).
ComplexMatrix destabilizing_delta(const RobustStabilityMargin& m) {
  if (m.Delta.size() == 0) return {};
  const bool grid = m.mu.peak_lower > 0.0 && m.critical_frequency == m.mu.peak_lower_frequency &&
                    m.upper == 1.0 / m.mu.peak_lower;
  return grid ? m.mu.worst.Delta : ComplexMatrix(m.Delta.cast<Complex>());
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

// The searches on the level k stop at this relative width of their bracket, or after
// kBisections sweeps (a threshold at k = 0: the nominal loop on the stability boundary; a margin
// that grows without bound).
constexpr double kLevelTolerance = 1e-3;
constexpr int kBisections = 60;
// The largest level tried (doubling from 1): a margin certified beyond it is reported as the
// level the last sweep certifies (≥ 2: twice the ranges), not searched further (each level is a
// sweep, and a sweep of a far re-centred loop can take seconds: bench BM_RobstabChainSkewed).
constexpr double kMaxLevel = 2.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Δₙ = diag(δᵢ I_rᵢ) of the nominal values (0 on the delays' channels: no delay).
Matrix nominal_perturbation(const UncertainModel& plant) {
  return perturbation(plant, nominal_values(plant));
}

// M re-centred at Δ = A: the loop of Δ'' for Δ = A + Δ'' (w = A z + v, v = Δ'' z).
StateSpace recentred(const StateSpace& M, const Matrix& A) {
  return feedback(M, StateSpace::gain(A), +1);
}

// The box at level k, Δ = (1 − k)Δₙ + Δ'' with ‖Δ''‖ ≤ k, and the margin of the loop re-centred
// at its centre (none when that loop is unstable).
struct Level {
  double k = 0.0;
  std::optional<RobustStabilityMargin> margin;
};

// The largest level whose box lies in the box certified by the sweep at level l (radius
// margin.lower about (1 − k)Δₙ): for each δᵢ, δₙ − c(1 + δₙ) ≥ (1 − k)δₙ − m and
// δₙ + c(1 − δₙ) ≤ (1 − k)δₙ + m. 0 when unstable; k itself when m = k.
double certified_level(const Level& l, const Matrix& nominal) {
  if (!l.margin) return 0.0;
  const double m = l.margin->lower;
  double c = m;
  for (Eigen::Index i = 0; i < nominal.rows(); ++i) {
    const double d = nominal(i, i);
    // A side of no room (1 ± δₙ = 0) stays at δₙ: it lies inside iff m ± k·δₙ ≥ 0.
    c = std::min(c, d > -1.0 ? (m + l.k * d) / (1.0 + d) : m + l.k * d >= 0.0 ? kInf : 0.0);
    c = std::min(c, d < 1.0 ? (m - l.k * d) / (1.0 - d) : m - l.k * d >= 0.0 ? kInf : 0.0);
  }
  return std::max(c, 0.0);
}

// The level of a point δ (Δ's diagonal; complex on a delay's channel, whose nominal is 0) about
// the nominals δₙ: the least k whose box holds it (inf beyond a side of no room).
double level_of(const ComplexMatrix& point, const Matrix& nominal) {
  double k = 0.0;
  for (Eigen::Index i = 0; i < point.rows(); ++i) {
    const Complex d = point(i, i) - nominal(i, i);
    const double room = d.real() > 0.0 ? 1.0 - nominal(i, i) : 1.0 + nominal(i, i);
    if (d != 0.0) k = std::max(k, room > 0.0 ? std::abs(d) / room : kInf);
  }
  return k;
}

// What the sweeps found: the largest certified level with the sweep that implies it, the least
// level of a destabilizing Δ of a sweep's lower bound (a pole on the axis) and that Δ, and the
// least level whose box's centre is unstable (a Δ off the axis, reported only when the lower
// bounds found none in reach).
struct Destabilizing {
  double level = kInf;
  ComplexMatrix point;
  double critical_frequency = 0.0;
};

struct Search {
  double certified = 0.0;
  Level certifying;
  Destabilizing axis, centre;
};

void record(Search& s, const Level& l, const Matrix& nominal) {
  const double c = certified_level(l, nominal);
  if (l.margin && c >= s.certified) {
    s.certified = c;
    s.certifying = l;
  }
  if (l.margin && l.margin->Delta.size() == 0) return;  // no destabilizing Δ found
  Destabilizing d{.point = ((1.0 - l.k) * nominal).cast<Complex>()};
  if (l.margin) {
    d.point += destabilizing_delta(*l.margin);
    d.critical_frequency = l.margin->critical_frequency;
  }
  d.level = level_of(d.point, nominal);
  Destabilizing& best = l.margin ? s.axis : s.centre;
  if (d.level < best.level) best = std::move(d);
}

// The least level where `holds`, above `good` (where it does not): doubling from 1 (up to
// kMaxLevel), then bisection to kLevelTolerance (kBisections steps at most). The levels tried are
// recorded by `at`.
template <class Holds, class At>
void least_level(double good, const Holds& holds, const At& at) {
  double bad = kInf;
  for (int i = 0; i < kBisections && !(bad - good <= kLevelTolerance * bad); ++i) {
    const double k = std::isfinite(bad) ? 0.5 * (good + bad) : std::max(1.0, 2.0 * good);
    if (k > kMaxLevel) return;
    (holds(at(k)) ? bad : good) = k;
  }
}

struct Growth {
  RobustStabilityMargin margin;
  ComplexMatrix point;  // the destabilizing Δ (δ about the centres), empty if none was found
  StateSpace nominal;   // the loop M at the nominal values
  bool on_axis = true;  // point puts a pole on the axis (else: an unstable box centre)
};

// The margin of ranges whose nominals are their centres: one μ sweep of M.
Growth centred_margin(const StateSpace& M, const UncertainModel& plant,
                      const RobstabOptions& options) {
  RobustStabilityMargin margin = robstab(M, plant.blocks(), options);
  ComplexMatrix point = destabilizing_delta(margin);
  return {.margin = std::move(margin), .point = std::move(point), .nominal = M};
}

// The margin of ranges that grow about nominals off their centres. The lower bound: the largest
// level the sweeps certify (certified_level), levels tried from 1 (doubling up to kMaxLevel while
// every one is certified), then within the bracket [certified, least uncertified level] the
// secant of robstab(M_k).lower − k (its margin after failing levels only; or just above the
// certified level: one step where the
// certified level does not depend on k, as for one parameter), the midpoint where two steps did
// not halve the bracket. The upper bound: the least level of the destabilizing Δs the sweeps
// found; if none lies in reach (a side of no room), a bisection on "robstab(M_k).upper ≤ k" (its
// Δ'' inside the box).
Growth grown_margin(const StateSpace& M, const UncertainModel& plant, const Matrix& nominal,
                    const RobstabOptions& options, bool certified) {
  Growth g{.nominal = recentred(M, nominal)};
  require(stability(g.nominal) == Stability::stable,
          "robstab: the loop at the nominal values is {} (expected stable: the ranges grow about "
          "it)",
          to_string(stability(g.nominal)));
  const BlockStructure blocks = plant.blocks();
  Search search;
  // The search's sweeps need μ's lower bound at its peaks only; the certifying one is redone
  // with the options as given (below).
  RobstabOptions searching = options;
  searching.mussv.lower_everywhere = false;
  searching.certify = certified;
  const auto sweep = [&](double k, const RobstabOptions& o) {
    const StateSpace Mk = recentred(M, (1.0 - k) * nominal);
    Level l{.k = k};
    if (stability(Mk) == Stability::stable) {
      l.margin = robstab(Mk, blocks, o);
      // The certified search: each box certified over every frequency, not on the grid.
      if (certified && l.margin->certified) l.margin->lower = l.margin->certified->lower;
    }
    record(search, l, nominal);
    return l;
  };
  const auto at = [&](double k) { return sweep(k, searching); };
  // g(k) = robstab(M_k).lower − k: ≥ 0 certifies level k; `pass` the largest level with
  // g ≥ 0 and `fail` the smallest with g < 0 (stable centres), for the secant.
  std::optional<std::pair<double, double>> pass, fail;
  double uncertified = kInf, k = 1.0, width = kInf;
  for (int i = 0; i < kBisections; ++i) {
    const Level l = at(k);
    if (certified_level(l, nominal) < k) uncertified = std::min(uncertified, k);
    if (l.margin) {
      const double gk = l.margin->lower - k;
      auto& side = gk >= 0.0 ? pass : fail;
      if (!side || (gk >= 0.0 ? k > side->first : k < side->first)) side = std::pair{k, gk};
    }
    const double lo = search.certified, w = uncertified - lo;
    if (!std::isfinite(lo) || (std::isfinite(w) && w <= kLevelTolerance * uncertified)) break;
    const double above = lo * (1.0 + 0.5 * kLevelTolerance);
    if (!std::isfinite(uncertified)) {
      k = std::max(above, 2.0 * k);
      if (k > kMaxLevel) break;
      continue;
    }
    // The secant of g through pass and fail (with fail alone its margin, g's fixed-point step;
    // else just above the certified level), inside the bracket; the midpoint where two steps
    // did not halve it. (Near the root a sweep can take seconds: 5.9 s of the 2L2JM case's
    // 7.3 s at 10⁻⁶ of it with a tolerance of 10⁻⁴.)
    double next = above;
    if (pass && fail)
      next =
          pass->first + pass->second * (fail->first - pass->first) / (pass->second - fail->second);
    else if (fail)
      next = fail->first + fail->second;
    // Aimed just below the root: a level certified there closes the bracket.
    next = std::max(next * (1.0 - 0.5 * kLevelTolerance), above);
    k = w > 0.5 * width || !(next > lo && next < uncertified) ? 0.5 * (lo + uncertified) : next;
    if (i % 2 == 1) width = w;
  }
  if (!std::isfinite(search.axis.level) && std::isfinite(uncertified))
    least_level(
        search.certified, [](const Level& l) { return !l.margin || l.margin->upper <= l.k; }, at);
  // μ of the loop re-centred at the certified level itself (its peak 1/lower there).
  if (search.certifying.margin && std::isfinite(search.certified) &&
      (options.mussv.lower_everywhere ||
       std::abs(search.certifying.k - search.certified) > kLevelTolerance * search.certified))
    sweep(search.certified, options);
  if (search.certifying.margin) {
    g.margin.mu = search.certifying.margin->mu;
    g.margin.certified = search.certifying.margin->certified;  // its cover (lower: the caller's)
  }
  const Destabilizing& found = std::isfinite(search.axis.level) ? search.axis : search.centre;
  g.margin.upper = found.level;
  // A destabilizing Δ at a lower level than the grid's certificate (a real parameter's μ spike
  // between grid points, docs/robust.md) bounds the certificate too.
  g.margin.lower = std::min(search.certified, found.level);
  g.margin.critical_frequency = found.critical_frequency;
  g.point = found.point;
  g.margin.Delta = found.point.real();
  g.on_axis = &found == &search.axis;
  return g;
}

// The certificate of ranges that grow about nominals off their centres: the same level search
// with each box certified over every frequency; its lower margin is the certified one, and its
// destabilizing Δ (found where a certificate failed hardest) replaces the grid search's when it
// lies at a lower level.
void certify_growth(const StateSpace& M, const UncertainModel& plant, const Matrix& nominal,
                    const RobstabOptions& options, Growth& growth) {
  Growth c = grown_margin(M, plant, nominal, options, true);
  CertifiedMargin certificate = c.margin.certified.value_or(CertifiedMargin{});
  certificate.lower = c.margin.certified ? c.margin.lower : 0.0;
  if (c.margin.upper < growth.margin.upper) {
    growth.margin.upper = c.margin.upper;
    growth.margin.critical_frequency = c.margin.critical_frequency;
    growth.margin.Delta = c.margin.Delta;
    growth.point = c.point;
    growth.on_axis = c.on_axis;
    growth.margin.lower = std::min(growth.margin.lower, growth.margin.upper);
  }
  growth.margin.certified = certificate;
}

// A plant without Δ (no parameter, no delay): the stability of its loop alone, margin inf.
PhysicalRobustStability without_uncertainty(const UncertainModel& plant, const StateSpace& K) {
  const StateSpace loop = robust_detail::negative_feedback_loop(plant.P, K);
  require(stability(loop) == Stability::stable,
          "robstab: the loop of the plant without uncertainty is {} (expected stable)",
          to_string(stability(loop)));
  PhysicalRobustStability r;
  r.margin.lower = r.margin.upper = kInf;
  return r;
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
    // A Δ found there below the grid's bound: the grid stepped over the spike, so its bound
    // holds (on the grid) for the smaller Δ's norm too.
    margin.lower = std::min(margin.lower, margin.upper);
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
  if (R == 0) return without_uncertainty(plant, K);
  // Δ's channels of the loop: the plant's inputs and outputs that K leaves (a channel d → e)
  // play no part in its stability.
  std::vector<Eigen::Index> delta(static_cast<std::size_t>(R));
  std::iota(delta.begin(), delta.end(), Eigen::Index(0));
  const StateSpace M = subsystem(robust_detail::negative_feedback_loop(plant.P, K), delta, delta);
  const Matrix nominal = nominal_perturbation(plant);
  const bool centred = nominals_centred(plant);
  RobstabOptions grid = options;
  grid.certify = false;
  Growth growth =
      centred ? centred_margin(M, plant, options) : grown_margin(M, plant, nominal, grid, false);
  if (!centred && options.certify) certify_growth(M, plant, nominal, options, growth);
  PhysicalRobustStability result{.margin = growth.margin};
  if (growth.point.size() == 0) return result;
  robust_detail::DestabilizingValues found =
      robust_detail::destabilizing_values(plant, growth.point, growth.margin.critical_frequency);
  result.destabilizing = std::move(found.values);
  result.delay_Delta = std::move(found.delay_Delta);
  result.poles =
      poles(robust_detail::negative_feedback_loop(evaluate(plant, result.destabilizing), K));
  // An unstable box centre: its rightmost pole, at the frequency of its imaginary part.
  Eigen::Index nearest = 0;
  if (!growth.on_axis) {
    result.poles.real().maxCoeff(&nearest);
    result.margin.critical_frequency = std::abs(result.poles(nearest).imag());
  }
  const Complex critical(0.0, result.margin.critical_frequency);
  if (growth.on_axis) (result.poles.array() - critical).abs().minCoeff(&nearest);
  result.critical_pole = result.poles(nearest);
  const double scale =
      std::max(result.margin.critical_frequency, poles(growth.nominal).cwiseAbs().minCoeff());
  result.axis_distance = std::abs(result.critical_pole - critical) / scale;
  return result;
}

}  // namespace quell
