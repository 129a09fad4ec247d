// H-infinity output-feedback synthesis (K. Glover, J. C. Doyle, Syst. Control Lett. 11, 1988;
// Doyle, Glover, Khargonekar, Francis, IEEE TAC 34(8), 1989): the optimal γ by bisection with a
// suboptimal two-Riccati solve at each γ, with MATLAB hinfsyn's conventions.
//
//   const HinfResult r = hinfsyn(P, /*nmeas=*/1, /*ncon=*/2);
//   r.K                 // u = K y, from the last nmeas outputs of P to its last ncon inputs
//   r.closed_loop_hinf  // ‖Fl(P, K)‖∞, computed independently of the synthesis (≤ γ)
#pragma once

#include <string>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

struct HinfOptions {
  double gamma_min = 0.0;   // bisection bracket; 0 and +inf: found automatically
  double gamma_max = 0.0;   // 0: automatic upper bound
  double gamma_tol = 1e-3;  // relative width of the final bracket
  // Plants with poles on or near the imaginary axis (rigid-body modes, ζ = 5e-5): the synthesis
  // runs on P with A shifted by −shift·I... the exact rule and its default are documented in
  // docs/control.md; the controller is always verified on the unshifted P.
  double shift = -1.0;  // −1: automatic; 0: none; > 0: this shift
};

struct HinfResult {
  StateSpace K;                     // the controller, u = K y (MATLAB sign convention)
  double gamma = 0.0;               // the achieved (suboptimal) γ of the final solve
  double closed_loop_hinf = 0.0;    // ‖Fl(P, K)‖∞ on the unshifted P, by quell::norm_hinf
  ComplexVector closed_loop_poles;  // of Fl(P, K) on the unshifted P, all stable
  double shift_used = 0.0;
  int iterations = 0;
  std::vector<std::string> warnings;  // e.g. the shift and its effect on γ
};

// P has inputs [w; u] (the last ncon are the controls u) and outputs [z; y] (the last nmeas are
// the measurements y). Checks the standard assumptions first and throws InvalidArgument naming
// the one that fails in plain words (e.g. "(A, B2) is not stabilizable: the mode at 0 rad/s
// (state q1) cannot be reached from the control inputs"), NumericalError when no γ in the
// bracket is achievable or when the controller does not stabilize the unshifted P (never returned
// as a success).
HinfResult hinfsyn(const StateSpace& P, Eigen::Index nmeas, Eigen::Index ncon,
                   const HinfOptions& options = {});

}  // namespace quell
