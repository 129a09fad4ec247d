// Time delays in linear models: the (n, n) Padé approximation of e^{−sT} for continuous models
// (Golub & Van Loan, "Matrix Computations", 4th ed., §9.3, the diagonal Padé coefficients;
// MATLAB pade), the exact discrete delay z^{−d}, and a model with its inputs or outputs delayed.
//
//   const StateSpace P = pade(0.1, 4);                       // e^{−0.1 s}, 4 states
//   const StateSpace Ld = delay_input(L, 3 * Ts);            // L discrete: z^{−3} on each input
#pragma once

#include "quell/lti/state_space.hpp"

namespace quell {

// The (n, n) Padé approximation of e^{−sT}: R(s) = N(−sT)/N(sT) with
// N(x) = Σ_{k=0}^{n} c_k x^k, c_k = (2n − k)! n! / ((2n)! k! (n − k)!). All-pass (|R(jω)| = 1),
// R(0) = 1, R(∞) = (−1)^n; near ω = 0, |e^{−jωT} − R(jω)| ≈ (n!)² (ωT)^{2n+1} / ((2n)!(2n+1)!).
// Realized in controllable canonical form of the scaled variable sT/ρ, ρ = (c_0/c_n)^{1/n} (the
// geometric mean of the pole magnitudes), so the companion coefficients lie in [1, 7] at n = 5
// and [1, 111] at n = 10 instead of reaching c_0/c_n ≈ 7e11 (n states, 1 input, 1 output).
// T = 0 gives the unit gain. Throws InvalidArgument unless T ≥ 0 is finite and 1 ≤ order ≤ 10.
StateSpace pade(double T, int order);

// How a delay T that is not a whole number of samples Ts is turned into d samples.
enum class DelayRounding {
  exact,  // T/Ts must be a whole number to 1e-9 relative (InvalidArgument otherwise)
  up,  // d = ⌈T/Ts⌉ (to the same tolerance): never shorter than asked, the conservative choice
};

// d = T/Ts samples by `rounding`. Throws InvalidArgument unless T ≥ 0 and Ts > 0 are finite, or
// (exact) when T/Ts is not whole; the message gives T, Ts, T/Ts and the two nearest multiples.
Eigen::Index delay_samples(double T, double Ts, DelayRounding rounding = DelayRounding::exact);

// z^{−d} on each of `channels` signals, sample time Ts: a shift register of d·channels states
// (y[k] = u[k − d], zero before k = d); d = 0 is the unit gain. Throws InvalidArgument unless
// d ≥ 0, channels ≥ 1 and Ts > 0 finite.
StateSpace discrete_delay(Eigen::Index d, double Ts, Eigen::Index channels = 1);

struct DelayOptions {
  int pade_order = 5;                             // continuous models: order of the Padé factor
  DelayRounding rounding = DelayRounding::exact;  // discrete models: T → samples
};

// sys with every input (delay_input) or every output (delay_output) delayed by T seconds: a
// discrete model gets the exact z^{−d} (d by options.rounding), a continuous one a Padé factor
// of options.pade_order per channel. States are [sys; delay] for delay_output and [delay; sys]
// for delay_input; the signal names and input groups of sys are kept. Throws InvalidArgument as
// pade and delay_samples do.
StateSpace delay_input(const StateSpace& sys, double T, const DelayOptions& options = {});
StateSpace delay_output(const StateSpace& sys, double T, const DelayOptions& options = {});

}  // namespace quell
