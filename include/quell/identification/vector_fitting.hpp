// Vector fitting (Gustavsen & Semlyen, "Rational approximation of frequency domain responses by
// vector fitting", IEEE Trans. Power Delivery 14(3), 1999), with relaxation (Gustavsen, "Improving
// the pole relocating properties of vector fitting", IEEE Trans. Power Delivery 21(3), 2006) and
// the fast QR-per-response solution (Deschrijver, Mrozowski, Dhaene & De Zutter, IEEE Microwave
// Wireless Compon. Lett. 18(6), 2008): a measured frequency response (e.g. tfestimate's H1)
// fitted by a rational model with common stable poles, returned as a state-space model.
//
// Each response f(x) (x = jω continuous, x = e^{jωTs} discrete) is fitted by
//   f(x) ≈ Σₙ rₙ/(x − aₙ) + d.
// An iteration relocates the poles: with σ(x) = Σₙ r̃ₙ/(x − aₙ) + d̃, the linear least-squares
// problem σ f ≈ Σₙ rₙ/(x − aₙ) + d (all responses, common r̃, d̃; relaxed by
// Re Σₖ σ(xₖ) = K in place of d̃ = 1) gives σ, whose zeros eig(A − b r̃ᵀ/d̃) are the new poles;
// unstable ones are reflected (continuous: Re a → −Re a; discrete: a → 1/ā). With the final
// poles the residues and d follow by linear least squares. Complex pairs are carried in real
// form (r = c′ + jc″ on the basis 1/(x − a) + 1/(x − ā), j/(x − a) − j/(x − ā)).
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

enum class VectorFittingWeight {
  uniform,            // every sample alike: the absolute error (Gustavsen & Semlyen)
  inverse_magnitude,  // 1/|f|: the relative error, so low peaks count as much as high ones
};

struct VectorFittingOptions {
  Eigen::Index order = 0;    // poles N (≥ 1): N/2 complex pairs (and a real pole for odd N)
  double Ts = 0.0;           // 0: continuous (x = jω); > 0: discrete (x = e^{jωTs}), ω ≤ π/Ts
  bool feedthrough = true;   // fit d (the model's D); false: D = 0
  int max_iterations = 50;   // pole relocations at most
  double tolerance = 1e-12;  // converged when no pole moves by more than this relative to |a|
  VectorFittingWeight weight = VectorFittingWeight::uniform;
};

struct VectorFittingResult {
  // Ts as the options; A block diagonal in real form (one N×N block per input, so N·m states),
  // B selecting the input, C the residues, D the fitted d.
  StateSpace model;
  ComplexVector poles;          // the N common poles, stable, complex pairs adjacent (Im > 0 first)
  double rms_error = 0.0;       // √(mean |f − fit|²) over every frequency and response
  double relative_error = 0.0;  // ‖f − fit‖ / ‖f‖ (Frobenius over frequencies and responses)
  int iterations = 0;           // pole relocations done
  bool converged = false;       // the poles settled within `tolerance` before max_iterations
};

// response[k] (p×m, the same for every k) sampled at w(k) (rad/s, ascending, ≥ 0, at least
// N + 1 frequencies, not all zero). The starting poles are N/2 pairs −β/100 ± jβ, β evenly
// spread over (w(0), w(K−1)) (Gustavsen & Semlyen §4), plus −(w(0) + w(K−1))/2 for odd N
// (mapped by e^{aTs} when discrete). Non-convergence is the `converged` flag, not an error.
// Throws InvalidArgument naming the input for an order < 1, too few frequencies, frequencies
// not ascending, negative or (discrete) above π/Ts, responses of unequal sizes, empty or not
// finite, Ts < 0, max_iterations < 1 or tolerance ≤ 0; NumericalError if an eigenvalue
// iteration fails.
VectorFittingResult vector_fitting(const Vector& w, const std::vector<ComplexMatrix>& response,
                                   const VectorFittingOptions& options);

}  // namespace quell
