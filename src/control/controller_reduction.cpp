// Controller reduction by stable/unstable decomposition and balanced reduction of the stable
// part (Zhou, Doyle & Glover, Robust and Optimal Control, 1996, §7.2 (balanced truncation and
// its bound) and §19.1 (controller reduction); the additive split by SLICOT TB01KD through
// quell::spectral_separation, as MATLAB balred does for an unstable model).
#include "quell/control/controller_reduction.hpp"

#include <cmath>

#include "quell/base/error.hpp"
#include "quell/linalg/spectral_separation.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/reduction/balred.hpp"

namespace quell {
namespace {

void check_options(const StateSpace& controller, const ControllerReductionOptions& o) {
  require(!controller.is_discrete(),
          "reduce_controller: the controller must be continuous (Ts = {} given); reduce it "
          "before discretizing",
          controller.Ts());
  require(o.order.has_value() != o.tol.has_value(),
          "reduce_controller: give exactly one of an order and a tolerance");
  require(std::isfinite(o.stability_margin) && o.stability_margin >= 0.0,
          "reduce_controller: stability_margin must be finite and >= 0, got {}",
          o.stability_margin);
  require(!o.order || (*o.order >= 0 && *o.order <= controller.nx()),
          "reduce_controller: order {} is outside 0..{} (the controller has {} states)",
          o.order.value_or(0), controller.nx(), controller.nx());
}

}  // namespace

ControllerReduction reduce_controller(const StateSpace& controller,
                                      const ControllerReductionOptions& options) {
  check_options(controller, options);
  const Eigen::Index n = controller.nx();
  // U⁻¹AU = blkdiag(A11, A22): A11 has Re λ < −margin (stable, reduced), A22 the rest (kept).
  const SpectralSeparation split = spectral_separation(controller.A(), controller.B(),
                                                       controller.C(), -options.stability_margin);
  const Eigen::Index ns = split.inside, nu = n - ns;
  require(!options.order || *options.order >= nu,
          "reduce_controller: order {} is below the {} unstable or marginal states (Re lambda >= "
          "-{} rad/s), which are kept",
          options.order.value_or(0), nu, options.stability_margin);
  if (ns == 0) return {.controller = controller, .split_off_states = n};
  const StateSpace stable(split.A.topLeftCorner(ns, ns), split.B.topRows(ns), split.C.leftCols(ns),
                          controller.D());
  const StateSpace kept(split.A.bottomRightCorner(nu, nu), split.B.bottomRows(nu),
                        split.C.rightCols(nu), Matrix::Zero(controller.ny(), controller.nu()));
  BalredOptions balanced{.method = options.method};
  if (options.order)
    balanced.order = *options.order - nu;
  else
    balanced.tol = options.tol;
  const BalancedReduction reduced = balred(stable, balanced);
  const StateSpace joined = parallel(kept, reduced.sys);
  return {
      .controller =
          joined.with_state_names(numbered_names("xk", joined.nx())).with_signals_of(controller),
      .split_off_states = nu,
      .hsv = reduced.hsv,
      .error_bound = reduced.error_bound,
      .rounded_from = reduced.order.rounded_from
                          ? std::optional<Eigen::Index>(*reduced.order.rounded_from + nu)
                          : std::nullopt};
}

}  // namespace quell
