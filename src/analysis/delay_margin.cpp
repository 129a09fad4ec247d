// Delay margin of a SISO loop (Skogestad & Postlethwaite, "Multivariable Feedback Control",
// 2nd ed., §2.4.1): at each gain crossover |L(jω_c)| = 1 an extra delay τ turns the phase by
// −ω_c τ, so the loop first reaches −1 at τ = PM/ω_c with PM = ∠L(jω_c) + π ∈ [0, 2π); roots of
// 1 + L e^{−sτ} cross the imaginary axis only at crossovers, so the margin is the smallest τ.
#include "quell/analysis/delay_margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/base/numbers.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

// Bisection on log ω stops at this relative width: far below any use of a margin.
constexpr double kCrossoverRtol = 1e-12;
// Widening of the default grid: three decades each way, then at most this many more.
constexpr double kWidenDecades = 3.0;
constexpr int kMaxExtraDecades = 20;
// A margin of m·Ts to this relative counts as m samples, which put a pole on the unit circle.
constexpr double kWholeSampleRtol = 1e-12;
// Poles damped less than this get extra grid points across their resonance peak.
constexpr double kLightDamping = 0.1;
constexpr int kResonancePoints = 20;

double log_magnitude(const StateSpace& L, double w) {
  return std::log(std::abs(freqresp(L, Vector::Constant(1, w)).response[0](0, 0)));
}

// Moves an end of the grid outward (factor > 1 up, < 1 down) while |L| − 1 keeps its sign and
// |L| still approaches 1 that way; stops at `limit`.
double widen(const StateSpace& L, double w, double factor, double limit) {
  for (int i = 0; i < kMaxExtraDecades; ++i) {
    const double next = factor > 1.0 ? std::min(w * factor, limit) : w * factor;
    if (next == w) break;
    const double here = log_magnitude(L, w), there = log_magnitude(L, next);
    if (std::signbit(here) != std::signbit(there)) return next;
    if (!(std::abs(there) < std::abs(here))) break;
    w = next;
  }
  return w;
}

// For each lightly damped pole (ζ < kLightDamping) with natural frequency ω_n in [low, high]:
// ω_n(1 + jζ/2), j = −20..20. A resonance is 2ζ wide (1e-4 for the thesis's ζ = 5e-5), far
// narrower than the log grid's steps, and a crossover pair across its peak would be missed.
void add_resonances(const StateSpace& L, double low, double high, std::vector<double>& w) {
  const ComplexVector p = poles(L);
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const Complex s = L.is_discrete() ? std::log(p[i]) / L.Ts() : p[i];
    const double wn = std::abs(s), zeta = wn > 0.0 ? -s.real() / wn : 1.0;
    if (!(std::abs(zeta) < kLightDamping) || s.imag() <= 0.0) continue;
    for (int j = -kResonancePoints; j <= kResonancePoints; ++j) {
      const double wj = wn * (1.0 + 0.5 * j * std::abs(zeta));
      if (wj >= low && wj <= high) w.push_back(wj);
    }
  }
}

Vector search_grid(const StateSpace& L, Eigen::Index points) {
  const Vector base = default_frequencies(L, 2);
  const double nyquist =
      L.is_discrete() ? std::numbers::pi / L.Ts() : std::numeric_limits<double>::infinity();
  const double decades = std::pow(10.0, kWidenDecades);
  const double low = widen(L, base[0] / decades, 0.1, 0.0);
  const double high = widen(L, std::min(base[1] * decades, nyquist), 10.0, nyquist);
  const Vector grid = logspace_frequencies(low, high, points);
  std::vector<double> w(grid.begin(), grid.end());
  add_resonances(L, low, high, w);
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return Eigen::Map<const Vector>(w.data(), Eigen::Index(w.size()));
}

// Bisection on log ω for the root of log|L| between a and b (of opposite signs).
double refine(const StateSpace& L, double a, double b) {
  const bool rising = log_magnitude(L, a) < 0.0;
  while (b - a > kCrossoverRtol * b) {
    const double mid = std::sqrt(a * b);
    ((log_magnitude(L, mid) < 0.0) == rising ? a : b) = mid;
  }
  return std::sqrt(a * b);
}

GainCrossover crossover_at(const StateSpace& L, double w) {
  const Complex value = freqresp(L, Vector::Constant(1, w)).response[0](0, 0);
  const double pm = std::fmod(std::arg(value) + std::numbers::pi, two_pi);
  return {.frequency = w, .phase_margin = pm, .delay = pm / w};
}

bool closed_loop_stable(const StateSpace& L) {
  const StateSpace unit = StateSpace::gain(Matrix::Identity(1, 1), L.Ts());
  return stability(feedback(L, unit)) == Stability::stable;
}

}  // namespace

DelayMargin delay_margin(const StateSpace& L, const DelayMarginOptions& options) {
  require(L.nu() == 1 && L.ny() == 1,
          "delay_margin: expected a SISO loop (1 input, 1 output), found {} inputs and {} outputs",
          L.nu(), L.ny());
  require(L.is_discrete() || std::abs(L.D()(0, 0)) < 1.0,
          "delay_margin: a continuous loop needs |D| < 1 (found {}): with |L(∞)| >= 1 a delay "
          "makes the loop of neutral type",
          L.D()(0, 0));
  require(options.grid_points >= 2, "delay_margin: grid_points must be >= 2, found {}",
          options.grid_points);
  DelayMargin result;
  result.closed_loop_stable = closed_loop_stable(L);
  const Vector w = search_grid(L, options.grid_points);
  const FrequencyResponse response = freqresp(L, w);
  for (Eigen::Index i = 0; i + 1 < w.size(); ++i) {
    const double here = std::abs(response.response[i](0, 0)) - 1.0;
    const double there = std::abs(response.response[i + 1](0, 0)) - 1.0;
    if (here == 0.0)
      result.crossovers.push_back(crossover_at(L, w[i]));
    else if (std::signbit(here) != std::signbit(there) && there != 0.0)
      result.crossovers.push_back(crossover_at(L, refine(L, w[i], w[i + 1])));
  }
  if (!result.closed_loop_stable) return result;
  result.margin = std::numeric_limits<double>::infinity();
  for (const GainCrossover& c : result.crossovers)
    if (c.delay < result.margin) {
      result.margin = c.delay;
      result.frequency = c.frequency;
    }
  if (L.is_discrete() && std::isfinite(result.margin))
    result.samples = Eigen::Index(std::ceil(result.margin / L.Ts() * (1.0 - kWholeSampleRtol))) - 1;
  return result;
}

}  // namespace quell
