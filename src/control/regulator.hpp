// The checked LQR solve shared by lqr and, on the dual problem, by lqe. Private to the control
// module.
#pragma once

#include <string>
#include <vector>

#include "quadratic_checks.hpp"
#include "quell/control/lqr.hpp"

namespace quell::control_detail {

// The design problem of one regulator: x' = Ax + Bu (or x[k+1] = ...), cost weights Q, R, N.
struct RegulatorProblem {
  const Matrix& A;
  const Matrix& B;
  const Matrix& Q;
  const Matrix& R;
  const Matrix& N;
  const std::vector<std::string>& state_names;
  double Ts;  // 0: continuous
};

// Runs the checks of quadratic_checks.hpp in the words given, then care / dare; throws
// NumericalError for a residual above kMaxRelativeResidual or a non-stable closed-loop pole.
LqrResult solve_regulator(const ProblemWords& words, const RegulatorProblem& problem);

}  // namespace quell::control_detail
