// The square-root method's ingredients (private to the reduction module): Gramian factors and the
// balancing projection, shared by balreal and balred.
#pragma once

#include "quell/analysis/gram.hpp"
#include "quell/linalg/svd.hpp"
#include "quell/lti/state_space.hpp"

namespace quell::detail {

struct SquareRootFactors {
  Matrix Wc, Wo;                   // the Gramians
  Matrix Lc, Lo;                   // Wc = Lc Lcᵀ, Wo = Lo Loᵀ
  SingularValueDecomposition svd;  // of Loᵀ Lc = U Σ Vᵀ (U, V only when asked for)
};

// Gramians by quell::gram, their Jacobi-scaled pivoted-LDLᵀ factors and the SVD (with the
// singular vectors when `vectors`).
SquareRootFactors square_root_factors(const StateSpace& sys, GramMethod method, bool vectors);

// The number of σ above n·eps·σ₁ (the numerically minimal order).
Eigen::Index numerical_rank(const Vector& hsv);

struct BalancingProjection {
  Matrix T;     // n×k: x ≈ T x̃
  Matrix Tinv;  // k×n: x̃ = Tinv x; Tinv T = I
};

// T = Lc V₁ Σ₁^{-1/2}, Tinv = Σ₁^{-1/2} U₁ᵀ Loᵀ on the first k singular triplets, each balanced
// state's sign chosen so that the largest entry of its row of Tinv B is positive (balanced
// realizations are unique up to such signs for distinct σ).
BalancingProjection balancing_projection(const SquareRootFactors& f, const Matrix& B,
                                         Eigen::Index k);

}  // namespace quell::detail
