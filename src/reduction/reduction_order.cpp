// Order selection for balanced reduction: the a-priori H∞ bound ‖G − G_r‖∞ ≤ 2·Σᵢ₌ᵣ₊₁ⁿ σᵢ
// (Glover, "All optimal Hankel-norm approximations of linear multivariable systems and their
// L∞-error bounds", Int. J. Control 39, 1984; Enns 1984), and rounding to whole complex pairs of
// the balanced A.
#include "quell/reduction/reduction_order.hpp"

#include <cmath>

#include "quell/base/error.hpp"

namespace quell {

using Index = Eigen::Index;

Index order_for_tolerance(const Vector& hsv, double tol) {
  require(std::isfinite(tol) && tol > 0.0, "reduction: tol must be finite and > 0, got {}", tol);
  Index r = hsv.size();
  double discarded = 0.0;
  while (r > 0 && 2.0 * (discarded + hsv(r - 1)) <= tol) discarded += hsv(--r);
  return r;
}

ReductionOrder keep_complex_pairs(const Matrix& balanced_A, Index r) {
  const Index n = balanced_A.rows();
  require(r >= 0 && r <= n, "reduction: order {} is outside 0..{} (the model has {} states)", r, n,
          n);
  Index boundary = 0;
  while (boundary < r) {
    const bool pair = boundary + 1 < n && [&] {
      const auto block = balanced_A.block<2, 2>(boundary, boundary);
      const double split = block(0, 0) - block(1, 1);
      return split * split + 4.0 * block(0, 1) * block(1, 0) < 0.0;
    }();
    boundary += pair ? 2 : 1;
  }
  if (boundary == r) return {r, std::nullopt};
  return {boundary, r};
}

}  // namespace quell
