// Exact zero-order-hold discretization of a continuous model with an input or output delay that
// need not be a whole number of samples (MATLAB c2d of a model with InputDelay / OutputDelay;
// Franklin, Powell & Workman, "Digital Control of Dynamic Systems", 3rd ed., §4.3.4 and §6.3: a
// delay τ = d·Ts + θ, 0 ≤ θ < Ts, splits each sample interval at θ), and the Thiran all-pass
// approximation of a fractional discrete delay (Thiran, "Recursive digital filters with maximally
// flat group delay", IEEE Trans. Circuit Theory 18, 1971; MATLAB thiran).
//
//   const StateSpace Gd = c2d_delayed(G, 0.01, {.input_delay = 0.025});   // 2.5 samples, exact
//   const StateSpace T = thiran(0.025, 0.01);                             // order 3 all-pass
#pragma once

#include <vector>

#include "quell/lti/state_space.hpp"

namespace quell {

struct SystemDelays {
  double input_delay = 0.0;   // s, on every input
  double output_delay = 0.0;  // s, on every output
  // Per channel (MATLAB's InputDelay / OutputDelay vectors), s: empty, or one entry per input
  // (output), added to input_delay (output_delay).
  std::vector<double> input_delays;
  std::vector<double> output_delays;
};

// zoh discretization of y_i(t) = ỹ_i(t − τo_i), ỹ = G(u_j(t − τi_j)), exact at the samples for
// piecewise-constant u, every channel with its own delay and both sides at once. With
// τi_j = d_j·Ts + θ_j (θ_j > 0) the plant sees u_j[k − d_j − 1] on the first θ_j of each interval
// and u_j[k − d_j] on the rest: x[k+1] = Φ x[k] + Σ_j Γ(Ts − θ_j) b_j u_j[k − d_j] +
// Φ(Ts − θ_j)Γ(θ_j) b_j u_j[k − d_j − 1], Φ(t) = e^{At}, Γ(t) = ∫₀ᵗ e^{As} ds B, with d_j + 1
// past values of u_j as states (d_j for θ_j = 0). With τo_i = d_i·Ts + θ_i (θ_i > 0): output i
// taken θ_i before the sample, ỹ_i(kTs + Ts − θ_i) (the inputs' switching inside the interval
// included), held for d_i + 1 samples (d_i for θ_i = 0). States: [the past inputs, channel by
// channel; x; the past outputs, channel by channel]. No delay at all: c2d(sys, Ts). Throws
// InvalidArgument if sys is discrete, Ts is not finite and positive, a delay is negative or not
// finite, or a per-channel vector has the wrong length (naming the side and the count).
StateSpace c2d_delayed(const StateSpace& sys, double Ts, const SystemDelays& delays);

// The order-N Thiran all-pass approximating z^{−D}, D = tau/Ts samples, N = ⌈D⌉ (MATLAB thiran):
// H(z) = z^{−N} A(z⁻¹)/A(z) with A(z) = Σ_k a_k z^{−k}, a_k = (−1)^k C(N, k) ∏_{i=0}^{N}
// (D − N + i)/(D − N + k + i); maximally flat group delay D at ω = 0, |H| = 1, stable for
// D > N − 1. A whole D gives the exact z^{−D}. Realized in controllable canonical form (N states,
// one input and output, sample time Ts). Throws InvalidArgument unless tau ≥ 0 and Ts > 0 are
// finite and D ≤ 100 (the coefficients then span no more than the double range).
StateSpace thiran(double tau, double Ts);

}  // namespace quell
