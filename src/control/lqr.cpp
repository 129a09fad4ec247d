// Linear-quadratic regulator (Kalman, "Contributions to the theory of optimal control", Bol. Soc.
// Mat. Mexicana 5, 1960; the cross term and the output weighting as in Anderson & Moore, Optimal
// Control: Linear Quadratic Methods, 1990, §2.4 and §6.1), MATLAB's lqr / dlqr / lqry
// conventions, through quell::care / quell::dare (SLICOT SB02MD or SB02OD on the balanced
// problem, then Newton refinement) after checks that name a failing condition in the design's
// own terms.
#include "quell/control/lqr.hpp"

#include "quell/base/error.hpp"
#include "quell/linalg/riccati.hpp"
#include "regulator.hpp"

namespace quell {
namespace control_detail {
namespace {

// care / dare reach ~1e-14 after Newton refinement on the thesis models; a relative residual
// above 1e-8 means the solution has fewer than eight correct digits: reported, not returned.
constexpr double kMaxRelativeResidual = 1e-8;

constexpr ProblemWords kRegulatorWords{
    .routine = "lqr",
    .Q = "Q",
    .R = "R",
    .N = "N",
    .pair = "(A, B)",
    .stabilizable = "stabilizable",
    .signals = "the inputs",
    .unobserved = "not weighted by Q (unobservable in the cost)",
};

}  // namespace

LqrResult solve_regulator(const ProblemWords& words, const RegulatorProblem& p) {
  const Time time = p.Ts > 0.0 ? Time::discrete : Time::continuous;
  require_weight_shapes(words, p.A.rows(), p.B.cols(), p.Q, p.R, p.N);
  require_positive_definite(words.routine, words.R, 0.5 * (p.R + p.R.transpose()));
  require_semidefinite_cost(words, p.Q, p.R, p.N);
  require_stabilizable(words, time, p.A, p.B, p.state_names, p.Ts);
  require_no_unweighted_boundary_mode(words, time, p.A, p.B, p.Q, p.R, p.N, p.state_names, p.Ts);
  RiccatiSolution s =
      time == Time::discrete ? dare(p.A, p.B, p.Q, p.R, p.N) : care(p.A, p.B, p.Q, p.R, p.N);
  require<NumericalError>(s.residual <= kMaxRelativeResidual,
                          "{}: the Riccati solution is inaccurate (relative residual {:.3g} > "
                          "{:.0e}); the problem is too ill-conditioned",
                          words.routine, s.residual, kMaxRelativeResidual);
  return {std::move(s.K), std::move(s.X), std::move(s.closed_loop_poles), s.residual};
}

}  // namespace control_detail

LqrResult lqr(const StateSpace& sys, const Matrix& Q, const Matrix& R, const Matrix& N) {
  return control_detail::solve_regulator(control_detail::kRegulatorWords,
                                         {sys.A(), sys.B(), Q, R, N, sys.state_names(), sys.Ts()});
}

LqrResult lqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, const Matrix& N) {
  return lqr(StateSpace(A, B, Matrix(0, A.cols())), Q, R, N);
}

LqrResult dlqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
               const Matrix& N) {
  // The sample time only selects the discrete equation; any Ts > 0 gives the same gain.
  return lqr(StateSpace(A, B, Matrix(0, A.cols()), Matrix(0, B.cols()), 1.0), Q, R, N);
}

QuadraticWeights output_weights(const StateSpace& sys, const Matrix& Qy, const Matrix& R,
                                const Matrix& N) {
  const Eigen::Index p = sys.ny(), m = sys.nu();
  require(Qy.rows() == p && Qy.cols() == p, "lqry: Qy must be {}x{} (outputs), got {}x{}", p, p,
          Qy.rows(), Qy.cols());
  require(R.rows() == m && R.cols() == m, "lqry: R must be {}x{} (inputs), got {}x{}", m, m,
          R.rows(), R.cols());
  require(N.size() == 0 || (N.rows() == p && N.cols() == m),
          "lqry: N must be {}x{} (outputs x inputs) or empty, got {}x{}", p, m, N.rows(), N.cols());
  const Matrix& C = sys.C();
  const Matrix& D = sys.D();
  const Matrix Ny = N.size() == 0 ? Matrix(Matrix::Zero(p, m)) : N;
  const Matrix DtN = D.transpose() * Ny;
  Matrix Q = C.transpose() * Qy * C;
  Matrix Ru = R + D.transpose() * Qy * D + DtN + DtN.transpose();
  Matrix Nx = C.transpose() * (Qy * D + Ny);
  return {0.5 * (Q + Q.transpose()), 0.5 * (Ru + Ru.transpose()), std::move(Nx)};
}

LqrResult lqry(const StateSpace& sys, const Matrix& Qy, const Matrix& R, const Matrix& N) {
  const QuadraticWeights w = output_weights(sys, Qy, R, N);
  return lqr(sys, w.Q, w.R, w.N);
}

}  // namespace quell
