// Test and benchmark models shaped like the thesis's: lightly damped modal state-space models
// (A block diagonal with 2×2 blocks [0 1; −ω² −2ζω], thesis section 3.8's ζ = 5e-5 where named
// "thesis-like"), seeded. One builder per variant; each variant keeps the numbers its callers
// were written against.
#pragma once

#include "quell/lti/state_space.hpp"

namespace quell::testing {

// One mode with position output: G(s) = b c / (s² + 2ζω s + ω²).
StateSpace single_mode(double omega, double zeta, double b, double c);

// Block-diagonal modal model: mode k has natural frequency omega(k) and damping zeta; B (2n×m)
// and C (p×2n) are given.
StateSpace modal_model(const Vector& omega, double zeta, const Matrix& B, const Matrix& C);

// `modes` modes with ω log-uniform in [wmin, wmax], B and C standard normal, seeded.
StateSpace random_modal_model(Eigen::Index modes, double zeta, double wmin, double wmax,
                              Eigen::Index inputs, Eigen::Index outputs, unsigned seed);

// x → T x with T = I + 0.1·N(0, 1/n) entries (seeded): a dense, well-conditioned realization of
// sys (same transfer matrix up to rounding).
StateSpace similarity_transformed(const StateSpace& sys, unsigned seed);

// x = T x̃ with T = diag(10^lo … 10^hi) (exponents evenly spaced over the states): the same
// system, (T⁻¹AT, T⁻¹B, CT, D), with its states' scales spread by 10^(hi − lo).
StateSpace states_scaled(const StateSpace& sys, double lo, double hi);

// The benchmarks' thesis-like model: states/2 modes (states even, ≥ 4), ζ = 5e-5,
// ω_k = 50·1000^(k/(modes−1)) rad/s (50 .. 5e4); inputs on the velocity states only, outputs on
// the positions only, entries N(0, 1) drawn mode by mode (seed 42).
StateSpace thesis_like_model(Eigen::Index states, Eigen::Index inputs, Eigen::Index outputs);

// The same modes (`modes` ≥ 2 of them) with every entry of B (2·modes × inputs) and C
// (outputs × 2·modes) N(0, 1), B drawn whole, then C (seed 42): the analysis benchmarks' variant.
StateSpace thesis_like_model_dense_io(Eigen::Index modes, Eigen::Index inputs,
                                      Eigen::Index outputs);

}  // namespace quell::testing
