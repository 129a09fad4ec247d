// Additive spectral decomposition of a continuous state-space model by an ordered real Schur form
// and a Sylvester decoupling (SLICOT TB01KD).
#pragma once

#include "quell/linalg/types.hpp"

namespace quell {

struct SpectralSeparation {
  Matrix A;  // U⁻¹AU = blkdiag(A11, A22): A11 (inside×inside) has Re λ < alpha, A22 the rest
  Matrix B;  // U⁻¹B
  Matrix C;  // CU
  Eigen::Index inside = 0;    // the order of A11
  ComplexVector eigenvalues;  // of A, in the order of the diagonal of A
};

// A n×n, B n×m, C p×n. Throws InvalidArgument on sizes or non-finite entries, NumericalError when
// the Schur form, its reordering or the decoupling fails (eigenvalues too close to alpha on both
// sides to separate).
SpectralSeparation spectral_separation(const Matrix& A, const Matrix& B, const Matrix& C,
                                       double alpha);

}  // namespace quell
