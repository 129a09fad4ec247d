// Balanced reduction of a stable model (MATLAB balred): balanced truncation or singular
// perturbation (matched DC gain), computed from the leading balanced states only.
#pragma once

#include <optional>

#include "quell/analysis/gram.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/reduction/modred.hpp"
#include "quell/reduction/reduction_order.hpp"

namespace quell {

struct BalredOptions {
  ModredMethod method = ModredMethod::match_dc;
  std::optional<Eigen::Index> order;  // states of the reduced model; exactly one of order, tol
  std::optional<double> tol;          // the smallest order with 2·Σ discarded σ ≤ tol
  GramMethod gram_method = GramMethod::automatic;
};

struct BalancedReduction {
  StateSpace sys;        // order.order states b1..br, signals of the input model
  Vector hsv;            // all n Hankel singular values, descending
  ReductionOrder order;  // rounded up so as not to split a complex pair (keep_complex_pairs)
  Eigen::Index minimal_order = 0;  // σ > n·eps·σ₁; a larger order is capped here
  double error_bound = 0.0;        // 2·Σ discarded σ
};

// Continuous or discrete (match_dc: continuous only). Throws InvalidArgument when sys is not
// stable, the order is outside 0..n, neither or both of order and tol are given; NumericalError
// when A₂₂ of the balanced model is singular (match_dc).
BalancedReduction balred(const StateSpace& sys, const BalredOptions& options);

}  // namespace quell
