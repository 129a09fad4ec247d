// The ℓ1 impulse-response sums of impulse_sums.hpp (Gevers & Li 1993, ch. 3): A^t B and C A^t
// advanced one sample at a time until they have decayed below double precision.
#include "codegen/impulse_sums.hpp"

#include <algorithm>

namespace quell::codegen::detail {
namespace {

// The sums stop when the remaining impulse response (‖A^t‖ relative to its largest value) is
// below double precision: further terms cannot change the bounds' leading digits.
constexpr double kDecayed = 1e-17;

}  // namespace

ImpulseSums impulse_sums(const StateSpace& K, Eigen::Index horizon) {
  const Eigen::Index n = K.nx();
  ImpulseSums s{Matrix::Zero(n, K.nu()), Matrix::Zero(K.ny(), n), Matrix::Zero(K.ny(), K.nu()), 0,
                false};
  Matrix AtB = K.B(), CAt = K.C();
  double largest = 0.0;
  for (Eigen::Index t = 0; t < horizon; ++t) {
    s.state_l1 += AtB.cwiseAbs();
    s.output_l1 += CAt.cwiseAbs();
    s.gain_l1 += (K.C() * AtB).cwiseAbs();
    s.horizon = t + 1;
    const double size = AtB.cwiseAbs().maxCoeff() + CAt.cwiseAbs().maxCoeff();
    largest = std::max(largest, size);
    if (size <= kDecayed * largest) {
      s.converged = true;
      break;
    }
    AtB = K.A() * AtB;
    CAt = CAt * K.A();
  }
  return s;
}

}  // namespace quell::codegen::detail
