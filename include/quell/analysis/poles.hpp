// Poles and stability of a state-space model (eigenvalues of A, LAPACK dgeev through Eigen).
#pragma once

#include "quell/lti/state_space.hpp"

namespace quell {

// Eigenvalues of A, in the order the eigen-solver returns them (empty for a static gain). Throws
// NumericalError if the QR algorithm does not converge.
ComplexVector poles(const StateSpace& sys);

// The pole of largest real part (continuous systems' stability), −∞ + 0j for a static gain.
Complex rightmost_pole(const StateSpace& sys);

enum class Stability { stable, marginal, unstable };

// stable: all Re λ < −tol·max(1, |λ|) (continuous) or |λ| < 1 − tol (discrete); marginal: none
// unstable but some on the boundary within that tolerance (rigid-body modes); else unstable.
Stability stability(const StateSpace& sys, double tol = 1e-10);
const char* to_string(Stability stability);

}  // namespace quell
