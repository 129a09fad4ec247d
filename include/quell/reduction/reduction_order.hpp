// The order of a reduced model: from an error tolerance, and rounded up so that it never splits
// the complex pair of a lightly damped mode.
#pragma once

#include <optional>

#include "quell/linalg/types.hpp"

namespace quell {

// The smallest r (0 ≤ r ≤ n) whose a-priori bound 2·Σᵢ₌ᵣ₊₁ⁿ σᵢ ≤ tol, for hsv descending. Throws
// InvalidArgument for tol ≤ 0 or not finite.
Eigen::Index order_for_tolerance(const Vector& hsv, double tol);

struct ReductionOrder {
  Eigen::Index order = 0;
  std::optional<Eigen::Index> rounded_from;  // the requested order, when it was rounded up
};

// Balanced states pair up where the 2×2 diagonal block of the balanced A on states (k, k+1) has
// complex eigenvalues ((a − d)² + 4bc < 0), from the first state down: a lightly damped mode
// becomes such a block, with two near-equal σ. Returns the smallest order ≥ r at a pair
// boundary. Throws InvalidArgument for r outside 0..n.
ReductionOrder keep_complex_pairs(const Matrix& balanced_A, Eigen::Index r);

}  // namespace quell
