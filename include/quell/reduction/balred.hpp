// Balanced reduction of a stable model (MATLAB balred): balanced truncation or singular
// perturbation (matched DC gain), computed from the leading balanced states only.
#pragma once

#include <optional>

#include "quell/analysis/gram.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/reduction/modred.hpp"
#include "quell/reduction/reduction_order.hpp"

namespace quell {

// Which Hankel singular values the reduction computes. all: every σ, by the square-root method
// on the Gramians' Cholesky factors (O(n³)). leading: only the order + 2 leading ones and their
// balanced states, by a Krylov method on Wc·Wo (O(n²) for a modal A; needs an order and a modal
// A). automatic: leading for an order on a modal (block-diagonal) A of at least
// kLeadingHsvMinStates states, all otherwise. Both fall back to all when the Krylov method does
// not reach its residual tolerance (BalancedReduction::all_hsv tells which was used).
enum class HsvScope { automatic, all, leading };
inline constexpr Eigen::Index kLeadingHsvMinStates = 128;

struct BalredOptions {
  ModredMethod method = ModredMethod::match_dc;
  std::optional<Eigen::Index> order;  // states of the reduced model; exactly one of order, tol
  std::optional<double> tol;          // the smallest order with 2·Σ discarded σ ≤ tol
  GramMethod gram_method = GramMethod::automatic;
  HsvScope hsv = HsvScope::automatic;
};

struct BalancedReduction {
  StateSpace sys;        // order.order states b1..br, signals of the input model
  Vector hsv;            // the Hankel singular values computed (HsvScope), descending
  bool all_hsv = true;   // hsv holds all n values; else the leading order + 2
  ReductionOrder order;  // rounded up so as not to split a complex pair (keep_complex_pairs)
  Eigen::Index minimal_order = 0;  // computed σ > n·eps·σ₁; a larger order is capped here
  // 2·Σ discarded σ; with the leading values only, its upper bound 2·√((n − r)·Σ_{i>r} σᵢ²),
  // Σ_{i>r} σᵢ² = trace(Wc Wo) − Σ_{i≤r} σᵢ² (Cauchy–Schwarz).
  double error_bound = 0.0;
};

// Continuous or discrete (match_dc: continuous only). Throws InvalidArgument when sys is not
// stable, the order is outside 0..n, neither or both of order and tol are given, hsv = leading
// without an order or without a modal A; NumericalError
// when A₂₂ of the balanced model is singular (match_dc).
BalancedReduction balred(const StateSpace& sys, const BalredOptions& options);

}  // namespace quell
