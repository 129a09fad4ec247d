// L∞ norm (peak gain over frequency) of a transfer matrix given by A, B, C, D, through SLICOT
// AB13DD (Bruinsma & Steinbuch 1990, the two-step Hamiltonian algorithm), and quell's own
// two-step level-set iteration (Boyd & Balakrishnan 1990) where AB13DD fails.
#pragma once

#include "quell/linalg/types.hpp"

namespace quell {

// How a PeakGain was obtained.
enum class PeakGainMethod {
  ab13dd,     // SLICOT AB13DD
  level_set,  // quell::linf_norm_level_set (AB13DD failed, or called directly)
};

struct PeakGain {
  double value;      // sup over ω of σ_max(G(jω)) (or G(e^{jωTs})); +inf if A has an eigenvalue
                     // on the imaginary axis (unit circle), whether or not B and C see it
  double frequency;  // ω (rad/s) where the peak is attained (+inf for a peak at infinite
                     // frequency, continuous only); for value = inf, the offending eigenvalue's
                     // |Im λ| (continuous) or |arg λ|/Ts (discrete)
  PeakGainMethod method = PeakGainMethod::ab13dd;
};

// G(s) = C (sI − A)⁻¹ B + D, continuous when Ts = 0, else discrete with sample time Ts.
// A n×n, B n×m, C p×n, D p×m, all finite. `tol` (0 ≤ tol < 1) is the relative accuracy of the
// result. AB13DD is called with equilibration (EQUIL = 'S'); an eigenvalue counts as on the
// boundary when |Re λ| < 1000·ε + ε·max|λ| (continuous) or | |λ| − 1 | < 1000·ε (discrete).
// When AB13DD fails (its QR/QZ or SVD does not converge, or it needs more than 30 iterations:
// lightly damped models of a few hundred states, ζ = 5e-5 and ω over three decades), the result
// is that of linf_norm_level_set (method = level_set). Throws InvalidArgument on sizes,
// non-finite entries, Ts < 0 or tol outside [0, 1); NumericalError only when the fallback fails
// too (see linf_norm_level_set).
PeakGain linf_norm(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                   double Ts = 0.0, double tol = 1e-10);

// The same L∞ norm by the two-step level-set iteration (Boyd & Balakrishnan, "A regularity
// result for the singular values of a transfer matrix and a quadratically convergent algorithm
// for computing its L∞-norm", Systems & Control Letters 15, 1990; Bruinsma & Steinbuch 1990),
// with the same result for A with an eigenvalue on the stability boundary (+inf; the test of
// linf_norm on the eigenvalues of A by LAPACK DGEEV). Lower bound γ from σ_max(D), G(0) and G at
// the frequency of every pole; then repeatedly: the level set of γ(1 + 2 tol)
// (quell::level_set_frequencies), γ ← the largest σ_max(G) at the midpoints of consecutive
// level-set frequencies, until the level set is empty or γ stops growing (then ‖G‖∞ < γ(1 + 2 tol)
// up to the axis tolerance of the level set), and the peak refined by golden-section search in its
// last level-set interval. Frequencies are evaluated by quell::HessenbergFrequencyResponse.
// Discrete models are mapped to continuous time by the bilinear transform z = (1 + s)/(1 − s),
// which keeps the norm (ω_d = 2 atan(ω_c)/Ts). Throws as linf_norm, and NumericalError when DGEEV
// does not converge on A, or neither MB03XD nor DGEEV on a Hamiltonian.
PeakGain linf_norm_level_set(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                             double Ts = 0.0, double tol = 1e-10);

}  // namespace quell
