// Kalman filter / linear-quadratic estimator (MATLAB lqe, and kalman's gain L), by duality with
// the regulator of quell/control/lqr.hpp.
//
//   const LqeResult e = lqe(plant, plant.B(), Matrix::Identity(1, 1), Matrix::Identity(1, 1));
//   e.L      // x̂' = A x̂ + B u + L (y − C x̂ − D u)
//   e.poles  // eig(A − L C), all stable
#pragma once

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

struct LqeResult {
  Matrix L;             // n×p observer gain
  Matrix P;             // n×n steady-state error covariance (stabilizing Riccati solution)
  ComplexVector poles;  // eigenvalues of A − L C (stable)
  double residual;      // relative residual of the (dual) Riccati equation
};

// The plant x' = Ax + Bu + Gw, y = Cx + Du + v (continuous, sys.Ts() = 0) or the same as a
// difference equation (discrete), with white noises E{wwᵀ} = Qn, E{vvᵀ} = Rn, E{wvᵀ} = Nn.
// G n×g, Qn g×g symmetric, Rn p×p symmetric, Nn g×p (empty = 0); A, C and Ts come from `sys`.
// Continuous: L = (P Cᵀ + G Nn) Rn⁻¹ with
//   A P + P Aᵀ − (P Cᵀ + G Nn) Rn⁻¹ (C P + Nnᵀ Gᵀ) + G Qn Gᵀ = 0.
// Discrete: the predictor gain L = (A P Cᵀ + G Nn)(C P Cᵀ + Rn)⁻¹ of
//   x̂[k+1] = A x̂[k] + B u[k] + L (y[k] − C x̂[k] − D u[k]) (MATLAB kalman's L; dlqe's M is
//   P Cᵀ (C P Cᵀ + Rn)⁻¹ for Nn = 0), P the a-priori covariance.
// Checks as lqr, in the estimator's words: Rn positive definite, Qn − Nn Rn⁻¹ Nnᵀ positive
// semidefinite, (A, C) detectable ("the mode at ... is not detectable from the outputs"), no
// mode on the stability boundary that the process noise G w does not excite. Throws
// InvalidArgument for those and for sizes, NumericalError as lqr.
LqeResult lqe(const StateSpace& sys, const Matrix& G, const Matrix& Qn, const Matrix& Rn,
              const Matrix& Nn = Matrix());

}  // namespace quell
