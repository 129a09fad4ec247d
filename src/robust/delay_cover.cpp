// The first-order cover of a delay up to τ (Skogestad & Postlethwaite 2005, §7.4):
// W(s) = k·τs / (1 + τs/2) = 2k − 2k·a / (s + a), a = 2/τ.
#include "quell/robust/delay_cover.hpp"

#include <cmath>

#include "quell/base/error.hpp"

namespace quell {

StateSpace delay_cover(double max_delay) {
  require(std::isfinite(max_delay) && max_delay > 0.0,
          "delay_cover: the maximum delay is {} s (expected a finite delay > 0)", max_delay);
  const double a = 2.0 / max_delay, k2 = 2.0 * kDelayCoverGain;
  return StateSpace(Matrix::Constant(1, 1, -a), Matrix::Constant(1, 1, a),
                    Matrix::Constant(1, 1, -k2), Matrix::Constant(1, 1, k2));
}

}  // namespace quell
