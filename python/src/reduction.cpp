// Hankel singular values, balanced realization and balanced reduction
// (include/quell/reduction/balreal.hpp, balred.hpp), as MATLAB hsvd / balreal / balred and
// python-control's balred(sys, orders, method), and the reduction of models with rigid modes
// (include/quell/reduction/reduce.hpp: split off, reduce the rest, re-attach; thesis BMDC).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/string_view.h>

#include <string_view>

#include "bindings.hpp"
#include "quell/base/error.hpp"
#include "quell/reduction/balreal.hpp"
#include "quell/reduction/balred.hpp"
#include "quell/reduction/reduce.hpp"

namespace quell::python {

using namespace nb::literals;

ModredMethod parse_balred_method(std::string_view method) {
  if (method == "matchdc") return ModredMethod::match_dc;
  if (method == "truncate") return ModredMethod::truncate;
  throw InvalidArgument(
      fmt::format("balred: method must be 'matchdc' or 'truncate', got '{}'", method));
}

namespace {

ReductionMethod parse_reduction_method(std::string_view method) {
  if (method == "matchdc") return ReductionMethod::match_dc;
  if (method == "truncate") return ReductionMethod::truncate;
  if (method == "modal") return ReductionMethod::modal;
  throw InvalidArgument(
      fmt::format("reduce: method must be 'matchdc', 'truncate' or 'modal', got '{}'", method));
}

}  // namespace

void bind_reduction(nb::module_& m) {
  m.def(
      "hsvd",
      [](const StateSpace& sys, std::optional<Eigen::Index> count) {
        return count ? hsvd(sys, *count) : hsvd(sys);
      },
      "sys"_a, "count"_a = nb::none(), nb::call_guard<nb::gil_scoped_release>(),
      "Hankel singular values of a stable model, descending: all n, or the `count` leading ones "
      "(O(n^2) on a large modal model). Raises InvalidArgument for an unstable or marginal "
      "model (split rigid modes off first) or a count outside 0..n.");

  nb::class_<BalancedRealization>(m, "BalancedRealization",
                                  "A balanced realization: sys (states b1..bn), hsv, x = T xb.")
      .def_ro("sys", &BalancedRealization::sys)
      .def_ro("hsv", &BalancedRealization::hsv)
      .def_ro("T", &BalancedRealization::T)
      .def_ro("Tinv", &BalancedRealization::Tinv)
      .def_ro("balance_error", &BalancedRealization::balance_error,
              "max |T^-1 Wc T^-T - Sigma| and |T^T Wo T - Sigma|, relative to sqrt(s_i s_j)");
  m.def(
      "balreal", [](const StateSpace& sys) { return balreal(sys); }, "sys"_a,
      nb::call_guard<nb::gil_scoped_release>(),
      "Balanced realization by the square-root method (both Gramians diag(hsv)). Raises "
      "InvalidArgument for an unstable model, NumericalError for a non-minimal one.");

  m.def(
      "balred",
      [](const StateSpace& sys, Eigen::Index order, std::string_view method) {
        return balred(sys, {.method = parse_balred_method(method), .order = order}).sys;
      },
      "sys"_a, "order"_a, "method"_a = "matchdc", nb::call_guard<nb::gil_scoped_release>(),
      "The reduced model of `order` states (rounded up so as not to split a complex pair) by "
      "balanced truncation ('truncate') or singular perturbation with matched DC gain "
      "('matchdc'), from the leading balanced states only on a large modal model. Raises "
      "InvalidArgument for an unstable model, an order outside 0..n or another method; "
      "NumericalError when A22 of the balanced model is singular (matchdc).");

  nb::class_<ReductionResult>(m, "ReductionResult", "A reduced model and its error figures.")
      .def_ro("sys", &ReductionResult::sys)
      .def_ro("order", &ReductionResult::order)
      .def_ro("hsv", &ReductionResult::hsv, "Hankel singular values of the oscillatory part")
      .def_ro("error_bound", &ReductionResult::error_bound, "2 * sum of the discarded hsv")
      .def_ro("hinf_error", &ReductionResult::hinf_error, "||G_osc - G_osc,red||inf")
      .def_ro("dc_gain_error", &ReductionResult::dc_gain_error);
  m.def(
      "reduce",
      [](const StateSpace& sys, Eigen::Index order, std::string_view method, bool hinf_error) {
        ReductionOptions options{.method = parse_reduction_method(method), .order = order};
        options.compute_hinf_error = hinf_error;
        return reduce(sys, options);
      },
      "sys"_a, "order"_a, "method"_a = "matchdc", "hinf_error"_a = true,
      nb::call_guard<nb::gil_scoped_release>(),
      "`quell reduce`: the rigid-body modes (|Re| <= 1e-3 rad/s) split off, the rest reduced by "
      "'matchdc' (BMDC), 'truncate' or 'modal', the rigid part re-attached; order counts the "
      "rigid states. hinf_error: also compute ||G_osc - G_osc,red||inf (O(n^3)). Raises "
      "InvalidArgument for an order outside the rigid states..n or another method.");
}

}  // namespace quell::python
