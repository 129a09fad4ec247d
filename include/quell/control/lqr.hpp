// Linear-quadratic regulator, continuous and discrete, with cross term (MATLAB lqr / dlqr /
// lqry conventions), on the CARE / DARE of quell::care and quell::dare.
//
//   const LqrResult r = lqry(plant, Matrix::Constant(1, 1, 1e6), Matrix::Identity(1, 1));
//   r.K      // u = −K x
//   r.poles  // eig(A − B K), all stable
#pragma once

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

struct LqrResult {
  Matrix K;             // m×n state-feedback gain, u = −K x
  Matrix X;             // n×n stabilizing solution of the Riccati equation
  ComplexVector poles;  // eigenvalues of A − B K (stable: Re < 0, or |.| < 1)
  double residual;      // relative residual of the Riccati equation (quell/linalg/riccati.hpp)
};

// Minimizes J = ∫ xᵀQx + uᵀRu + 2xᵀNu dt (continuous, sys.Ts() = 0) or Σ xᵀQx + uᵀRu + 2xᵀNu
// (discrete, sys.Ts() > 0) for x' = Ax + Bu (x[k+1] = Ax[k] + Bu[k]); only A and B of `sys`
// are used. Q n×n symmetric, R m×m symmetric, N n×m (empty = 0).
// Checks before solving, each an InvalidArgument naming the condition in plain words: sizes,
// finiteness and symmetry; R positive definite; Q − N R⁻¹ Nᵀ positive semidefinite; (A, B)
// stabilizable (a PBH test at every eigenvalue on or beyond the stability boundary, naming the
// mode, its frequency and the state where the PBH null vector is largest, e.g. "the mode at
// lambda = 0+0i (0 rad/s) is not stabilizable from the inputs (... at state q1_dot ...)"); no mode
// of A − B R⁻¹ Nᵀ on the boundary that Q − N R⁻¹ Nᵀ does not see. The Riccati solve balances the
// problem (state scaling, quell::balancing_scales) and refines by Newton steps, which is enough for
// unscaled lightly damped modal models (ζ = 5e-5, ω up to 5e4 rad/s, 800 states; docs/control.md).
// Throws NumericalError when the solve fails, when the relative residual exceeds 1e-8, or when a
// closed-loop pole is not stable: a non-stabilizing gain is never returned.
LqrResult lqr(const StateSpace& sys, const Matrix& Q, const Matrix& R, const Matrix& N = Matrix());

// The same from matrices: continuous (MATLAB lqr(A, B, Q, R, N)) and discrete (dlqr).
LqrResult lqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
              const Matrix& N = Matrix());
LqrResult dlqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
               const Matrix& N = Matrix());

// The weights of a cost on the outputs y = Cx + Du, J = ∫ yᵀQy y + uᵀRu + 2yᵀNu, as state
// weights (MATLAB lqry): Q = CᵀQy C, R = R + DᵀQy D + DᵀN + NᵀD, N = CᵀQy D + CᵀN.
struct QuadraticWeights {
  Matrix Q, R, N;
};
// Qy p×p symmetric, R m×m, N p×m (empty = 0); InvalidArgument on sizes.
QuadraticWeights output_weights(const StateSpace& sys, const Matrix& Qy, const Matrix& R,
                                const Matrix& N = Matrix());

// lqr(sys, output_weights(sys, Qy, R, N)) (MATLAB lqry).
LqrResult lqry(const StateSpace& sys, const Matrix& Qy, const Matrix& R,
               const Matrix& N = Matrix());

}  // namespace quell
