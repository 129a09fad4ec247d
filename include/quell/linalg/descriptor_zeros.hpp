// Zeros and Kronecker structure of a descriptor system pencil by SLICOT AG08BD (Misra, Van Dooren
// & Varga, "Computation of structural invariants of generalized state-space systems",
// Automatica 30, 1994): orthogonal reductions of [A − λE, B; C, D] to a regular pencil
// Af − λEf with the same finite zeros, whose generalized eigenvalues (LAPACK DGGEV) are returned.
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"

namespace quell {

struct DescriptorZeros {
  ComplexVector finite;                       // the finite (Smith) zeros, in QZ's order
  Eigen::Index infinite = 0;                  // the number of infinite zeros (AG08BD's NIZ)
  Eigen::Index normal_rank = 0;               // of the system pencil S(λ)
  std::vector<Eigen::Index> right_kronecker;  // right (column) Kronecker indices
  std::vector<Eigen::Index> left_kronecker;   // left (row) Kronecker indices
};

// The zeros of the descriptor system E x' = A x + B u, y = C x + D u: the finite λ where
// S(λ) = [A − λE, B; C, D] ((n + p)×(n + m)) loses its normal rank, and its infinite and
// singular structure; for E = I the invariant zeros of (A, B, C, D) (quell::invariant_zeros).
// A, E n×n, B n×m, C p×n, D p×m. Throws InvalidArgument naming `routine` and the matrix for
// sizes that do not agree or non-finite entries, NumericalError if QZ does not converge.
DescriptorZeros descriptor_zeros(const Matrix& E, const Matrix& A, const Matrix& B, const Matrix& C,
                                 const Matrix& D, const char* routine = "descriptor_zeros");

}  // namespace quell
