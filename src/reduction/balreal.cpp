// Hankel singular values and balanced realization by the square-root method (square_root.cpp:
// Laub, Heath, Paige & Ward 1987; Tombs & Laub 1987), with the check that the result is balanced.
#include "quell/reduction/balreal.hpp"

#include <algorithm>

#include "leading_balancing.hpp"
#include "quell/base/error.hpp"
#include "quell/reduction/balred.hpp"
#include "square_root.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// max |(X − Σ)ᵢⱼ| / √(σᵢσⱼ).
double distance_from_balanced(const Matrix& X, const Vector& sigma) {
  const Vector r = sigma.cwiseSqrt();
  Matrix difference = X;
  difference.diagonal() -= sigma;
  return (difference.array() / (r * r.transpose()).array()).abs().maxCoeff();
}

BalancedRealization balance(const StateSpace& sys, const detail::SquareRootFactors& f, Index k) {
  const Vector hsv = f.svd.sigma;
  const detail::BalancingProjection p = detail::balancing_projection(f, sys.B(), k);
  const Matrix Wc_balanced = p.Tinv * f.Wc * p.Tinv.transpose();
  const Matrix Wo_balanced = p.T.transpose() * f.Wo * p.T;
  const StateSpace balanced =
      StateSpace(p.Tinv * sys.A() * p.T, p.Tinv * sys.B(), sys.C() * p.T, sys.D(), sys.Ts())
          .with_state_names(numbered_names("b", k))
          .with_signals_of(sys);
  return {balanced,
          hsv,
          p.T,
          p.Tinv,
          f.Wc.diagonal(),
          f.Wo.diagonal(),
          Wc_balanced.diagonal(),
          Wo_balanced.diagonal(),
          std::max(distance_from_balanced(Wc_balanced, hsv.head(k)),
                   distance_from_balanced(Wo_balanced, hsv.head(k)))};
}

}  // namespace

Vector hsvd(const StateSpace& sys, GramMethod method) {
  if (sys.nx() == 0) return Vector(0);
  return detail::square_root_factors(sys, method, 0).svd.sigma;
}

Vector hsvd(const StateSpace& sys, Index count, GramMethod method) {
  const Index n = sys.nx();
  require(count >= 0 && count <= n, "hsvd: count {} is outside 0..{} (the model has {} states)",
          count, n, n);
  const bool leading = method != GramMethod::dense && n >= kLeadingHsvMinStates && count > 0 &&
                       count < n - 1 && modal_blocks(sys.A()).has_value();
  if (!leading) return hsvd(sys, method).head(count);
  const Matrix Wc = gram(sys, GramianType::controllability, GramMethod::modal);
  const Matrix Wo = gram(sys, GramianType::observability, GramMethod::modal);
  if (const auto b = detail::leading_balancing(Wc, Wo, count)) return b->sigma;
  return detail::square_root_factors(Wc, Wo, 0).svd.sigma.head(count);
}

BalancedRealization balreal(const StateSpace& sys, GramMethod method) {
  const Index n = sys.nx();
  require(n > 0, "balreal: the model has no states");
  const detail::SquareRootFactors f = detail::square_root_factors(sys, method, sys.nx());
  const Vector& hsv = f.svd.sigma;
  const Index rank = detail::numerical_rank(hsv);
  require<NumericalError>(rank == n,
                          "balreal: the model is not minimal: Hankel singular value {} of {} is "
                          "{:.3g} (sigma1 = {:.3g}); use minimal_balreal",
                          rank + 1, n, rank < n ? hsv(rank) : 0.0, hsv(0));
  return balance(sys, f, n);
}

BalancedRealization minimal_balreal(const StateSpace& sys, GramMethod method) {
  require(sys.nx() > 0, "balreal: the model has no states");
  const detail::SquareRootFactors f = detail::square_root_factors(sys, method, sys.nx());
  return balance(sys, f, detail::numerical_rank(f.svd.sigma));
}

}  // namespace quell
