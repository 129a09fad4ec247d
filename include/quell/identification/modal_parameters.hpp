// Modal parameters of an identified discrete model (Ewins, Modal Testing, 2nd ed., §4.3; Juang,
// Applied System Identification, 1994, §5.4): each eigenvalue z of A mapped to s = ln(z)/Ts,
// natural frequency ω = |s|, damping ratio ζ = −Re(s)/|s|, and the mode shape at the outputs
// C v (v the eigenvector of z), complex and normalized.
#pragma once

#include <complex>
#include <vector>

#include "quell/lti/state_space.hpp"

namespace quell {

struct IdentifiedMode {
  std::complex<double> z;  // the discrete pole, Im z > 0
  std::complex<double> s;  // ln(z)/Ts, rad/s
  double frequency = 0.0;  // natural frequency |s|, rad/s
  double frequency_hz = 0.0;
  double damping = 0.0;  // −Re(s)/|s|; negative for a growing mode
  ComplexVector shape;   // C v at the outputs, its largest entry 1 (zero if the outputs miss it)
};

// One mode per complex pair of eigenvalues of the discrete model's A (Im z > 0), sorted by
// natural frequency; real eigenvalues (no oscillation) are not modes and are left out. Throws
// InvalidArgument for a continuous model (Ts = 0); NumericalError if the eigenvalue iteration
// does not converge.
std::vector<IdentifiedMode> modal_parameters(const StateSpace& discrete_model);

}  // namespace quell
