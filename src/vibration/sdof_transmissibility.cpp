// The displacement transmissibility of a base-excited single-degree-of-freedom oscillator:
// thesis eq. 2-6 (S. S. Rao, Mechanical Vibrations, 5th ed., section 3.6.2, eq. 3.68) and its
// peak, from dT²/d(r²) = 0: 2ζ²r⁴ + r² − 1 = 0.
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/vibration/transmissibility.hpp"

namespace quell {

double sdof_transmissibility(double r, double zeta) {
  require(std::isfinite(r) && r >= 0.0, "SDOF transmissibility: r must be ≥ 0, got {}", r);
  require(std::isfinite(zeta) && zeta >= 0.0, "SDOF transmissibility: ζ must be ≥ 0, got {}", zeta);
  const double two_zeta_r = 2.0 * zeta * r;
  const double one_minus_r2 = 1.0 - r * r;
  return std::sqrt((1.0 + two_zeta_r * two_zeta_r) /
                   (one_minus_r2 * one_minus_r2 + two_zeta_r * two_zeta_r));
}

double sdof_transmissibility_peak_ratio(double zeta) {
  require(std::isfinite(zeta) && zeta > 0.0, "SDOF transmissibility: ζ must be > 0, got {}", zeta);
  // r² = (√(1 + 8ζ²) − 1)/(4ζ²) = 2/(√(1 + 8ζ²) + 1): the second form has no cancellation for
  // small ζ.
  return std::sqrt(2.0 / (std::sqrt(1.0 + 8.0 * zeta * zeta) + 1.0));
}

}  // namespace quell
