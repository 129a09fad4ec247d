// Brent's method by Boost.Math (R. P. Brent, Algorithms for Minimization without Derivatives,
// 1973, ch. 5; boost::math::tools::brent_find_minima).
#include "quell/linalg/brent_maximum.hpp"

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

#include "quell/base/error.hpp"

namespace quell {

BrentMaximum brent_maximum(const std::function<double(double)>& f, double a, double b) {
  require(std::isfinite(a) && std::isfinite(b) && a <= b,
          "brent_maximum: the interval [a, b] must be finite with a <= b, got [{}, {}]", a, b);
  if (a == b) return {a, f(a)};
  // On t in [−1, 1] Boost's relative tolerance acts on the position within the interval, not on
  // the magnitude of x (a resonance at 5000 rad/s with a half-bandwidth of 0.25 rad/s would
  // otherwise be located only to 1.5e-8 · 5000).
  const double centre = 0.5 * (a + b), half = 0.5 * (b - a);
  const auto at = [&](double t) { return std::clamp(centre + half * t, a, b); };
  std::uintmax_t iterations = kBrentMaxIterations;
  const auto [t, negated] =
      boost::math::tools::brent_find_minima([&](double s) { return -f(at(s)); }, -1.0, 1.0,
                                            std::numeric_limits<double>::digits, iterations);
  return {at(t), -negated};
}

}  // namespace quell
