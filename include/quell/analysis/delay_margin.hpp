// Delay margin of a SISO loop: the smallest extra loop delay that destabilizes the negative
// feedback loop 1/(1 + L) (Skogestad & Postlethwaite, "Multivariable Feedback Control", 2nd ed.,
// §2.4.1: DM = PM/ω_c, minimized over all gain crossovers ω_c).
//
//   const DelayMargin m = delay_margin(L);   // L = k/s: m.margin = π/(2k) at ω = k
//   if (L.is_discrete()) m.samples;          // whole samples of extra delay still stable
#pragma once

#include <Eigen/Core>
#include <vector>

#include "quell/lti/state_space.hpp"

namespace quell {

// One gain crossover |L(jω)| = 1.
struct GainCrossover {
  double frequency = 0.0;     // ω_c, rad/s
  double phase_margin = 0.0;  // ∠L(jω_c) + π wrapped to [0, 2π), rad
  double delay = 0.0;         // phase_margin / ω_c, s: the delay that puts a pole at jω_c
};

struct DelayMargin {
  std::vector<GainCrossover> crossovers;  // ascending in frequency
  bool closed_loop_stable = false;        // 1/(1 + L) without extra delay
  // The smallest delay over the crossovers, s; +inf when there is no crossover (the loop
  // tolerates any delay) and 0 when the closed loop is already unstable.
  double margin = 0.0;
  double frequency = 0.0;  // the crossover attaining it, rad/s (0 without one)
  // Discrete loops: the largest whole number of samples d with d·Ts < margin, i.e. z^{−d}
  // in the loop keeps it stable and z^{−(d+1)} does not (−1 when L is continuous, the closed
  // loop unstable or the margin unbounded).
  Eigen::Index samples = -1;
};

struct DelayMarginOptions {
  // Points of the logarithmic search grid (quell::default_frequencies for L); 41 more points
  // ω_n(1 + jζ/2), |j| ≤ 20, go across each resonance of a pole with ζ < 0.1, so the narrow
  // peaks of lightly damped modes (ζ = 5e-5) are not stepped over. Each sign change of |L| − 1
  // between neighbours is refined by bisection to a relative 1e-12 in ω. A crossover pair
  // closer than the grid's step elsewhere is missed: raise this then.
  Eigen::Index grid_points = 4000;
};

// L is a 1×1 open loop, continuous (s = jω) or discrete (z = e^{jωTs}, ω up to π/Ts); the
// closed loop is u = −y. The search grid spans default_frequencies(L) widened by three decades
// each way, then by further decades (up to 20) while |L| − 1 keeps its sign at an end where |L|
// still moves towards 1 (integrators, high gains). Throws InvalidArgument unless L has one input
// and one output, and for a continuous L with |D| ≥ 1 (the delayed loop is then of neutral type
// and no delay margin exists); NumericalError if L has a pole on the search grid.
DelayMargin delay_margin(const StateSpace& L, const DelayMarginOptions& options = {});

}  // namespace quell
