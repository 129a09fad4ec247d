// Balanced reduction from the leading balanced states only (square_root.cpp: the truncated
// square-root method of Tombs & Laub 1987; for large modal models leading_balancing.cpp: a
// Krylov method on Wc·Wo). Balanced truncation: (T₁ᵀ⁻ A T₁, ...). Singular perturbation (matched
// DC) by reciprocity (Liu & Anderson, "Singular perturbation approximation of balanced systems",
// Int. J. Control 50, 1989): the reciprocal system G(1/s), realized by (A⁻¹, A⁻¹B, −CA⁻¹, D −
// CA⁻¹B), has the same Gramians, and ((A⁻¹)₁₁)⁻¹ = A₁₁ − A₁₂A₂₂⁻¹A₂₁ (the Schur complement), so the
// singular perturbation of the balanced model is the reciprocal of the balanced truncation of the
// reciprocal system. Cost O(n²r) after the SVD and one solve with A (block by block for a modal A),
// instead of the full n×n balanced model and A₂₂⁻¹.
#include "quell/reduction/balred.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "leading_balancing.hpp"
#include "quell/analysis/modal_solve.hpp"
#include "quell/base/error.hpp"
#include "square_root.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// Reciprocal condition number below which a matrix to invert counts as singular.
constexpr double kBalredSingularRcond = 1e-14;

StateSpace truncated(const StateSpace& sys, const Matrix& T, const Matrix& Tinv) {
  return StateSpace(Tinv * sys.A() * T, Tinv * sys.B(), sys.C() * T, sys.D(), sys.Ts());
}

StateSpace singular_perturbation(const StateSpace& sys, const Matrix& T, const Matrix& Tinv) {
  require(!sys.is_discrete(), "balred: match_dc needs a continuous model (Ts = {} given)",
          sys.Ts());
  Matrix TB(T.rows(), T.cols() + sys.nu());
  TB << T, sys.B();
  const StateMatrixSolve solve = solve_state_matrix(sys.A(), TB);
  require<NumericalError>(solve.rcond > kBalredSingularRcond,
                          "balred: match_dc needs a nonsingular A (rcond {:.3g})", solve.rcond);
  const Matrix X = solve.X.leftCols(T.cols());   // A⁻¹T₁
  const Matrix Y = solve.X.rightCols(sys.nu());  // A⁻¹B
  const Matrix D0 = sys.D() - sys.C() * Y;       // G(0)
  if (T.cols() == 0) return StateSpace::gain(D0);
  // The reciprocal system's truncation: (A⁻¹)₁₁ = Tinv A⁻¹ T, Tinv A⁻¹ B, −C A⁻¹ T, G(0).
  const Eigen::PartialPivLU<Matrix> R(Matrix(Tinv * X));
  require<NumericalError>(R.rcond() > kBalredSingularRcond,
                          "balred: match_dc needs a nonsingular A22 of the balanced model, but "
                          "the reciprocal condition number of its Schur complement is {:.3g}",
                          R.rcond());
  const Matrix Rinv_B = R.solve(Matrix(Tinv * Y));
  const Matrix C_rec = -sys.C() * X;
  const Matrix Ar = R.inverse();
  return StateSpace(Ar, Rinv_B, -C_rec * Ar, D0 - C_rec * Rinv_B);
}

// Whether the leading Hankel singular values suffice (BalredOptions::hsv); throws for an
// explicit `leading` that cannot apply.
bool leading_applies(const StateSpace& sys, const BalredOptions& options) {
  if (options.hsv == HsvScope::all || options.gram_method == GramMethod::dense) return false;
  const bool modal = modal_blocks(sys.A()).has_value();
  if (options.hsv == HsvScope::leading) {
    require(options.order.has_value(), "balred: hsv = leading needs an order, not a tolerance");
    require(modal, "balred: hsv = leading needs a modal (block-diagonal) A");
    return true;
  }
  return options.order && modal && sys.nx() >= kLeadingHsvMinStates;
}

// The balanced truncation or singular perturbation on the leading balanced states T (n×probe),
// Tinv (probe×n), keeping `wanted` of them or, so as not to split a complex pair, one more.
BalancedReduction reduce_on(const StateSpace& sys, const BalredOptions& options,
                            const detail::BalancingProjection& p, Index wanted) {
  const ReductionOrder order = keep_complex_pairs(Matrix(p.Tinv * sys.A() * p.T), wanted);
  const Index r = order.order;
  const Matrix T = p.T.leftCols(r);
  const Matrix Tinv = p.Tinv.topRows(r);
  const StateSpace reduced = options.method == ModredMethod::match_dc
                                 ? singular_perturbation(sys, T, Tinv)
                                 : truncated(sys, T, Tinv);
  return {.sys = reduced.with_state_names(numbered_names("b", r)).with_signals_of(sys),
          .order = order};
}

BalancedReduction from_factors(const StateSpace& sys, const BalredOptions& options,
                               detail::SquareRootFactors f) {
  const Index n = sys.nx();
  const Index asked =
      options.order ? *options.order : order_for_tolerance(f.svd.sigma, *options.tol);
  require(asked >= 0 && asked <= n, "balred: order {} is outside 0..{} (the model has {} states)",
          asked, n, n);
  if (!options.order) f.svd = svd_leading(f.product, std::min(asked + 2, n));
  const Vector hsv = f.svd.sigma;
  const Index rank = detail::numerical_rank(hsv, n);
  const Index wanted = std::min(asked, rank);
  const Index probe = std::min(wanted + 2, rank);
  BalancedReduction result =
      reduce_on(sys, options, detail::balancing_projection(f, sys.B(), probe), wanted);
  result.hsv = hsv;
  result.minimal_order = rank;
  result.error_bound = 2.0 * hsv.tail(n - result.order.order).sum();
  return result;
}

BalancedReduction from_leading(const StateSpace& sys, const BalredOptions& options,
                               const detail::LeadingBalancing& b) {
  const Index n = sys.nx();
  const Index rank = detail::numerical_rank(b.sigma, n);
  const Index wanted = std::min(*options.order, rank);
  const Index probe = std::min(wanted + 2, rank);
  detail::BalancingProjection p{b.T.leftCols(probe), b.Tinv.topRows(probe)};
  detail::orient_balanced_states(p, sys.B());
  BalancedReduction result = reduce_on(sys, options, p, wanted);
  const Index r = result.order.order;
  result.hsv = b.sigma;
  result.all_hsv = false;
  result.minimal_order = rank;
  // The trace carries the rounding of its n² terms: n·eps relative.
  const double tail_squares = std::max(0.0, b.trace - b.sigma.head(r).squaredNorm()) +
                              double(n) * std::numeric_limits<double>::epsilon() * b.trace;
  result.error_bound = 2.0 * std::sqrt(double(n - r) * tail_squares);
  return result;
}

}  // namespace

BalancedReduction balred(const StateSpace& sys, const BalredOptions& options) {
  require(options.order.has_value() != options.tol.has_value(),
          "balred: give exactly one of an order and a tolerance");
  const Index n = sys.nx();
  const auto require_order = [n](Index order) {
    require(order >= 0 && order <= n, "balred: order {} is outside 0..{} (the model has {} states)",
            order, n, n);
  };
  if (options.order) require_order(*options.order);
  if (leading_applies(sys, options)) {
    const Matrix Wc = gram(sys, GramianType::controllability, GramMethod::modal);
    const Matrix Wo = gram(sys, GramianType::observability, GramMethod::modal);
    const Index vectors = std::min(*options.order + 2, n);
    if (const auto b = detail::leading_balancing(Wc, Wo, vectors))
      return from_leading(sys, options, *b);
    return from_factors(sys, options, detail::square_root_factors(Wc, Wo, vectors));
  }
  // Two singular vector pairs beyond the order decide whether it splits a pair; by a tolerance,
  // the order comes from the values first.
  return from_factors(
      sys, options,
      detail::square_root_factors(sys, options.gram_method,
                                  options.order ? std::min(*options.order + 2, n) : 0));
}

}  // namespace quell
