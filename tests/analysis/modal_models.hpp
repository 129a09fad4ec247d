// Test models of the analysis tests: lightly damped modal state-space models as in the thesis
// (A block diagonal with 2×2 blocks [0 1; −ω² −2ζω]), seeded.
#pragma once

#include "quell/lti/state_space.hpp"

namespace quell::testing {

// One mode with position output: G(s) = b c / (s² + 2ζω s + ω²).
StateSpace single_mode(double omega, double zeta, double b, double c);

// Block-diagonal modal model: mode k has natural frequency omega(k) and damping zeta; B (2n×m)
// and C (p×2n) are given.
StateSpace modal_model(const Vector& omega, double zeta, const Matrix& B, const Matrix& C);

// `modes` modes with ω log-uniform in [wmin, wmax], B and C standard normal, seeded.
StateSpace random_modal_model(Eigen::Index modes, double zeta, double wmin, double wmax,
                              Eigen::Index inputs, Eigen::Index outputs, unsigned seed);

// x → T x with T = I + 0.1·N(0, 1/n) entries (seeded): a dense, well-conditioned realization of
// sys (same transfer matrix up to rounding).
StateSpace similarity_transformed(const StateSpace& sys, unsigned seed);

}  // namespace quell::testing
