// Helpers of the robust tests on the thesis arms (test_two_link_mu_design.cpp,
// test_five_dof_*.cpp): the channels robstab takes, hinfsyn's controller sign as robstab's and
// monte_carlo's, the loop at any parameter values and delay, Monte Carlo with a delay, the worst
// sample of a Monte-Carlo run, robstab's grid for a lightly damped loop, and the bisection of a
// destabilizing value. Header-only: the user links quell::robust.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/lti/delay.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell/robust/upper_lft.hpp"

namespace quell::testing {

// The model without its first disturbance input and performance output (d and e after Δ's): the
// loop robstab takes, where K uses every other input and output.
inline UncertainModel control_channels(const UncertainModel& arm) {
  const Eigen::Index R = arm.perturbation_size();
  std::vector<Eigen::Index> out, in;
  for (Eigen::Index i = 0; i < R; ++i) out.push_back(i), in.push_back(i);
  for (Eigen::Index i = R + 1; i < arm.P.ny(); ++i) out.push_back(i);
  for (Eigen::Index i = R + 1; i < arm.P.nu(); ++i) in.push_back(i);
  return {
      .P = subsystem(arm.P, out, in), .parameters = arm.parameters, .repetitions = arm.repetitions};
}

// u = K y (hinfsyn's sign) as robstab's and monte_carlo's u = −K y.
inline StateSpace negated(const StateSpace& K) { return StateSpace(K.A(), K.B(), -K.C(), -K.D()); }

// The stable sample of largest H∞ (d → e): the worst sampled plant (empty if none is stable).
inline std::vector<double> worst_sample(const MonteCarloResult& mc) {
  Eigen::Index worst = -1;
  for (Eigen::Index k = 0; k < mc.hinf.size(); ++k)
    if (mc.stable[std::size_t(k)] && (worst < 0 || mc.hinf(k) > mc.hinf(worst))) worst = k;
  return worst < 0 ? std::vector<double>{} : mc.values[std::size_t(worst)];
}

// The loop of K (u = K y) around the control channels of `arm` (control_channels) at any
// parameter values (outside the ranges too) and a delay θ on every control (a Padé factor of
// `pade` order; 0: none).
inline StateSpace loop_at(const UncertainModel& arm, const StateSpace& K,
                          const std::vector<double>& values, double delay = 0.0, int pade = 6) {
  StateSpace G = upper_lft(arm.P, perturbation(arm, values));
  if (delay > 0.0) G = delay_input(G, delay, {.pade_order = pade});
  return feedback(G, K, +1);
}

inline std::vector<double> nominal_values(const UncertainModel& arm) {
  std::vector<double> v;
  for (const UncertainParameter& p : arm.parameters) v.push_back(p.nominal);
  return v;
}

// Monte Carlo with a delay: `samples` seeded parameter sets (usample) and delays θ uniform in
// [0, max_delay] from the same seed; the number of stable loops (poles).
inline int stable_with_delay(const UncertainModel& arm, const StateSpace& K, int samples,
                             std::uint64_t seed, double max_delay) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> delay(0.0, max_delay);
  int stable = 0;
  for (const std::vector<double>& v : usample(arm, samples, seed))
    stable += stability(loop_at(arm, K, v, delay(generator))) == Stability::stable;
  return stable;
}

// robstab's grid for a lightly damped loop: 200 log-spaced points over 0.1–10⁴ rad/s and the
// damped frequency |Im λ| of each of the loop's poles, where μ of a complex block peaks within
// ~ζω. It does not catch a real parameter's axis crossing either (docs/robust.md "5-DOF arm":
// robstab gave 58.2 on it, 10.6 on its default grid, for a margin of 0.214 by the poles).
inline Vector modal_grid(const StateSpace& loop) {
  std::vector<double> w;
  const Vector log = logspace_frequencies(0.1, 1e4, 200);
  w.assign(log.data(), log.data() + log.size());
  const ComplexVector p = poles(loop);
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (p(i).imag() > 0.0) w.push_back(p(i).imag());
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return Eigen::Map<const Vector>(w.data(), Eigen::Index(w.size()));
}

// The least parameter value in (stable, unstable) at which loop(value) is unstable (closed-loop
// poles), by bisection to 1e-4 of the bracket.
template <class Loop>
double destabilizing_value(Loop loop, double stable, double unstable) {
  const double width = std::abs(unstable - stable);
  while (std::abs(unstable - stable) > 1e-4 * width) {
    const double mid = 0.5 * (stable + unstable);
    (quell::stability(loop(mid)) == Stability::stable ? stable : unstable) = mid;
  }
  return unstable;
}

}  // namespace quell::testing
