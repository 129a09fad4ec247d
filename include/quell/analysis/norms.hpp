// System norms: H2 (from a Gramian) and H∞ (peak gain: a certified frequency search on modal
// models, SLICOT AB13DD or quell's level-set iteration through linalg on the others).
#pragma once

#include "quell/lti/state_space.hpp"

namespace quell {

// H2 norm sqrt(trace(C Wc Cᵀ)) (continuous; + D Dᵀ term in discrete time). +inf when sys is not
// stable or, continuous, D ≠ 0 — as MATLAB norm(sys, 2).
double norm_h2(const StateSpace& sys);

// How a HinfNorm was obtained.
enum class HinfMethod {
  unstable,    // a pole on the stability boundary or outside it: value = +inf
  modal_grid,  // modal search, certified by a frequency grid with a proven bound between points
  ab13dd,      // quell::linf_norm by SLICOT AB13DD
  level_set,   // quell::linf_norm by quell's level-set iteration (AB13DD failed)
};

// "unstable", "modal_grid", "ab13dd", "level_set".
const char* to_string(HinfMethod method);

struct HinfNorm {
  double value;           // sup σ_max(G); +inf when sys has a pole on the stability boundary or is
                          // unstable
  double peak_frequency;  // rad/s where it is attained; for value = inf, |Im λ| (continuous) or
                          // |arg λ|/Ts (discrete) of the offending pole
  double upper_bound;     // ‖G‖∞ ≤ upper_bound: proven (up to the rounding of G(jω)) for
                          // modal_grid, value·(1 + 2 tol) by the algorithm's tolerance otherwise
  HinfMethod method;
};

// `tol`: relative accuracy of value (0 ≤ tol < 1). value is the gain at peak_frequency, so it
// never exceeds the norm (beyond rounding).
//
// Continuous models whose A is block diagonal with 1×1 and 2×2 blocks (quell::modal_blocks),
// optionally with dense diagonal blocks of total order ≤ 64 (the error system of a reduction,
// blkdiag(A_modal, A_reduced)), take the modal search: the gain at every mode's peak
// frequency, the best refined by golden-section search, then a grid over [0, ∞) refined until a
// proven bound of σ_max between its points (second order, from the pole–residue form) stays
// below value·(1 + max(tol, 1e-9)) everywhere; a larger gain found on the way becomes the value.
// O(n·p·m) per frequency, no O(n³) step (measured, ζ = 5e-5, 3 inputs, 1 output: 1.3 ms at 200
// states, 16 ms at 800, 0.1 s at 2000). upper_bound is the proven bound (larger only if 200000
// grid intervals do not suffice). The Hamiltonian level-set test is not used on these models: it
// costs more at every size measured (6.5 ms at 60 states, 0.19 s at 200, O(n³)). Stability of
// such a model is decided from its blocks' poles by the test of quell::stability.
//
// Every other model (general A, discrete modal models, modal models whose residues cannot be
// formed: a 2×2 block with a double real pole, a dense block with ill-conditioned eigenvectors)
// is decided by quell::stability with its default tolerance and, if stable, goes to
// quell::linf_norm (AB13DD, and where it fails quell's level-set iteration). peak_frequency is
// +inf for a peak at infinite frequency (continuous, |D| dominating). Throws InvalidArgument for
// tol outside [0, 1); NumericalError only when an eigenvalue solver fails on A itself.
HinfNorm norm_hinf(const StateSpace& sys, double tol = 1e-10);

}  // namespace quell
