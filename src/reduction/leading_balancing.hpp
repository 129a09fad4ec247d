// The leading balanced states of a large stable model from its Gramians alone, without their
// factors or any O(n³) step (private to the reduction module; used by balred).
#pragma once

#include <optional>

#include "quell/linalg/types.hpp"

namespace quell::detail {

struct LeadingBalancing {
  Vector sigma;        // the k leading Hankel singular values, descending
  Matrix T;            // n×k: Wc Wo T = T Σ², Tᵀ Wo T = Σ
  Matrix Tinv;         // k×n: Σ⁻¹ Tᵀ Wo; Tinv T = I, Tinv Wc Tinvᵀ = Σ
  double trace = 0.0;  // trace(Wc Wo) = Σ of all σ²
  double residual = 0.0;  // ‖P̂Q̂T̂ − T̂Σ²‖_F / (‖P̂‖_F‖Q̂‖_F‖T̂‖_F) in the scaled coordinates
};

// The k leading eigenpairs of Wc Wo (k < n) by implicitly restarted Arnoldi (Spectra) on the
// diagonally scaled product, refined by a Rayleigh–Ritz step in the Wo inner product. Costs a few
// dozen products with Wc and Wo (O(n²) each). Returns nothing when the method does not apply or
// does not reach its tolerance (a zero Gramian diagonal, no convergence, a residual above 1e-9,
// a leading σ that is not positive): the caller then takes the dense square-root path.
std::optional<LeadingBalancing> leading_balancing(const Matrix& Wc, const Matrix& Wo,
                                                  Eigen::Index k);

}  // namespace quell::detail
