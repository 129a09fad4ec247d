// Modal parameters from the eigen-decomposition of a discrete model (Ewins, Modal Testing, 2nd
// ed., §4.3; Juang, Applied System Identification, §5.4): s = ln(z)/Ts, ω = |s|, ζ = −Re(s)/|s|,
// shapes C v normalized to their largest entry.
#include "quell/identification/modal_parameters.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"

namespace quell {
namespace {

// The shape scaled so that its entry of largest modulus is 1: complex shapes compare by value
// whatever the eigenvector's arbitrary complex scale. A mode the outputs do not see keeps its
// zero shape.
ComplexVector normalized_shape(const ComplexVector& shape) {
  Eigen::Index largest = 0;
  if (shape.cwiseAbs().maxCoeff(&largest) == 0.0) return shape;
  return shape / shape(largest);
}

}  // namespace

std::vector<IdentifiedMode> modal_parameters(const StateSpace& discrete_model) {
  require(discrete_model.is_discrete(),
          "modal_parameters: expected a discrete model (Ts > 0), got a continuous one");
  const double Ts = discrete_model.Ts();
  const Eigen::EigenSolver<Matrix> eigen(discrete_model.A());
  require<NumericalError>(eigen.info() == Eigen::Success,
                          "modal_parameters: the eigenvalues of A did not converge");
  std::vector<IdentifiedMode> modes;
  for (Eigen::Index k = 0; k < eigen.eigenvalues().size(); ++k) {
    const std::complex<double> z = eigen.eigenvalues()(k);
    if (z.imag() <= 0.0) continue;
    IdentifiedMode mode;
    mode.z = z;
    mode.s = std::log(z) / Ts;
    mode.frequency = std::abs(mode.s);
    mode.frequency_hz = mode.frequency / (2 * std::numbers::pi);
    mode.damping = -mode.s.real() / mode.frequency;
    mode.shape = normalized_shape(discrete_model.C() * eigen.eigenvectors().col(k));
    modes.push_back(std::move(mode));
  }
  std::sort(modes.begin(), modes.end(), [](const IdentifiedMode& a, const IdentifiedMode& b) {
    return a.frequency < b.frequency;
  });
  return modes;
}

}  // namespace quell
