// Analysis of descriptor models E x' = A x + B u (quell::DescriptorSystem): poles as the finite
// eigenvalues of the pencil A − λE with the infinite ones counted (LAPACK DGGEV), Gramians by the
// generalized Lyapunov equations (SLICOT SG03AD) and their Cholesky factors (SLICOT SG03BD), the
// frequency response C (sE − A)⁻¹ B + D.
#pragma once

#include "quell/analysis/gram.hpp"
#include "quell/linalg/generalized_eigenvalues.hpp"
#include "quell/linalg/types.hpp"
#include "quell/lti/descriptor_system.hpp"

namespace quell {

// The finite poles and the number of infinite ones (E singular). Throws as
// generalized_eigenvalues (a singular pencil: NumericalError).
GeneralizedEigenvalues poles(const DescriptorSystem& sys);

// The Gramians of the model, equal to those of explicit_state_space(sys) when E is invertible:
// Wc = X with A X Eᵀ + E X Aᵀ + B Bᵀ = 0 (discrete: A X Aᵀ − E X Eᵀ + B Bᵀ = 0), and
// Wo = Eᵀ Y E with Aᵀ Y E + Eᵀ Y A + Cᵀ C = 0 (discrete: Aᵀ Y A − Eᵀ Y E + Cᵀ C = 0). Needs the
// pencil stable (finite poles with Re < 0, |λ| < 1 discrete) and E invertible: NumericalError
// otherwise, naming the least stable pole or the singular E.
Matrix gram(const DescriptorSystem& sys, GramianType type);

// The Gramians as Cholesky factors, W = Rᵀ R with R n×n upper triangular (diagonal ≥ 0), without
// forming W or B Bᵀ (SLICOT SG03BD, Hammarling's method for the generalized equations above):
// Wc's factor directly; Wo = Eᵀ Y E from Y = Sᵀ S as the triangular factor of S E (a QR
// factorization). Needs the same as gram (NumericalError otherwise, naming the pole or E).
Matrix gram_factor(const DescriptorSystem& sys, GramianType type);

// G(jω) = C (jωE − A)⁻¹ B + D (discrete: z = e^{jωTs}) at ω ≥ 0 rad/s. Throws InvalidArgument
// for a negative or non-finite ω, NumericalError when jωE − A is singular (a pole at ω).
ComplexMatrix freqresp(const DescriptorSystem& sys, double omega);

}  // namespace quell
