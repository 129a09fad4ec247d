// Test helper: the response of a discrete model by its recurrence, x[k+1] = A x[k] + B u[k],
// y[k] = C x[k] + D u[k] from x = 0 — the second method the delay tests compare with.
#pragma once

#include "quell/lti/state_space.hpp"

namespace quell::testing {

// y (samples × p) for the inputs u (samples × m).
inline Matrix discrete_response(const StateSpace& sys, const Matrix& u) {
  Vector x = Vector::Zero(sys.nx());
  Matrix y(u.rows(), sys.ny());
  for (Eigen::Index k = 0; k < u.rows(); ++k) {
    const Vector uk = u.row(k).transpose();
    y.row(k) = (sys.C() * x + sys.D() * uk).transpose();
    x = sys.A() * x + sys.B() * uk;
  }
  return y;
}

}  // namespace quell::testing
