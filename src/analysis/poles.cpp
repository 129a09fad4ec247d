// Poles as the eigenvalues of A (quell::eigenvalues, LAPACK DGEEV: balancing, Hessenberg reduction
// and the Francis double-shift QR algorithm, Golub & Van Loan §7.5), and the stability
// classification of quell/analysis/poles.hpp.
#include "quell/analysis/poles.hpp"

#include <cmath>
#include <limits>

#include "least_stable_pole.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/eigenvalues.hpp"

namespace quell {
namespace {

// How far λ lies outside the stability region, scaled so that the tolerance of
// quell/analysis/poles.hpp reads `margin > tol` (unstable) and `margin ≥ −tol` (on the boundary).
double boundary_margin(Complex pole, bool discrete) {
  if (discrete) return std::abs(pole) - 1.0;
  return pole.real() / std::max(1.0, std::abs(pole));
}

}  // namespace

ComplexVector poles(const StateSpace& sys) {
  if (sys.nx() == 0) return ComplexVector(0);
  return eigenvalues(sys.A(), "poles", "A");
}

Complex rightmost_pole(const StateSpace& sys) {
  const ComplexVector p = poles(sys);
  if (p.size() == 0) return {-std::numeric_limits<double>::infinity(), 0.0};
  Eigen::Index k = 0;
  p.real().maxCoeff(&k);
  return p(k);
}

Stability stability(const StateSpace& sys, double tol) {
  require(std::isfinite(tol) && tol >= 0.0, "stability: tol must be finite and >= 0, got {}", tol);
  if (sys.nx() == 0) return Stability::stable;
  const auto worst = detail::least_stable_pole(sys, poles(sys));
  const double margin = boundary_margin(worst.pole, sys.is_discrete());
  if (margin > tol) return Stability::unstable;
  return margin >= -tol ? Stability::marginal : Stability::stable;
}

const char* to_string(Stability stability) {
  switch (stability) {
    case Stability::stable:
      return "stable";
    case Stability::marginal:
      return "marginal";
    case Stability::unstable:
      return "unstable";
  }
  return "unknown";
}

namespace detail {

LeastStablePole least_stable_pole(const StateSpace& sys, const ComplexVector& poles) {
  const bool discrete = sys.is_discrete();
  Eigen::Index worst = 0;
  for (Eigen::Index i = 1; i < poles.size(); ++i)
    if (boundary_margin(poles(i), discrete) > boundary_margin(poles(worst), discrete)) worst = i;
  const Complex pole = poles(worst);
  const double frequency = discrete ? std::abs(std::arg(pole)) / sys.Ts() : std::abs(pole.imag());
  return {pole, frequency};
}

}  // namespace detail
}  // namespace quell
