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
  Matrix product;                  // Loᵀ Lc
  SingularValueDecomposition svd;  // of Loᵀ Lc = U Σ Vᵀ (leading U, V only as asked for)
};

// Gramians by quell::gram, their Jacobi-scaled pivoted-LDLᵀ factors and the SVD with all singular
// values and the `vectors` leading singular vector pairs (0 ≤ vectors ≤ n; all of them via DGESDD,
// fewer via quell::svd_leading, whose cost does not grow with the full U and V).
SquareRootFactors square_root_factors(const StateSpace& sys, GramMethod method,
                                      Eigen::Index vectors);
// The same from Gramians already computed.
SquareRootFactors square_root_factors(Matrix Wc, Matrix Wo, Eigen::Index vectors);

// The number of σ above n·eps·σ₁ (the numerically minimal order), for the leading σ of a model
// with n states, or for all of them (n = hsv.size()).
Eigen::Index numerical_rank(const Vector& hsv, Eigen::Index n);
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

// The sign convention above applied to a projection in place: balanced state i is negated when
// the largest entry of row i of Tinv B is negative.
void orient_balanced_states(BalancingProjection& p, const Matrix& B);

}  // namespace quell::detail
