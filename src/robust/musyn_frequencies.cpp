// musyn's default grid of frequencies (quell/robust/musyn.hpp): from a decade below the slowest
// flexible mode of the generalized plant to a decade above its fastest pole (a plant mode or a
// weight's pole), where μ of a vibration loop has its peaks (Skogestad & Postlethwaite 2005,
// §8.12: the D scales need to be fitted only where μ matters). The rigid modes are left out:
// their poles at 0 have no frequency to resolve, and a grid two decades below the slowest pole
// (quell::default_frequencies) reaches 1e-3 rad/s on the 2L2JM, where the fitted scales get poles
// next to the rigid mode and the K step fails (docs/robust.md).
#include <algorithm>
#include <cmath>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/robust/musyn.hpp"

namespace quell {
namespace {

// A pole of natural frequency below this fraction of the fastest is rigid: a defective zero
// eigenvalue (a rigid mode's pair) is perturbed by rounding to about √ε·‖A‖ ≈ 1.5e-8‖A‖, and the
// slowest flexible mode of a structure is far above 1e-6 of its fastest.
constexpr double kRigidFraction = 1e-6;
constexpr double kDecade = 10.0;

}  // namespace

Vector musyn_frequencies(const StateSpace& P, Eigen::Index points) {
  require(P.Ts() == 0.0, "musyn_frequencies: P is discrete (Ts = {}), expected a continuous plant",
          P.Ts());
  require(points >= 2, "musyn_frequencies: points is {} (expected ≥ 2)", points);
  const ComplexVector p = poles(P);
  const double fastest = p.size() > 0 ? p.cwiseAbs().maxCoeff() : 0.0;
  if (!(fastest > 0.0)) return default_frequencies(P, points);
  double slowest = fastest;
  for (const Complex& pole : p)
    if (std::abs(pole) > kRigidFraction * fastest) slowest = std::min(slowest, std::abs(pole));
  return logspace_frequencies(slowest / kDecade, fastest * kDecade, points);
}

}  // namespace quell
