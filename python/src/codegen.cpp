// Controller code for a microcontroller (include/quell/codegen/): the float32-friendly
// realization (balanced or modal), the portable C99 of one step as strings (the δ-operator
// increment form, Middleton & Goodwin 1990, ch. 2) and the first-order float32 error bound
// (Higham 2002, §3.1), as `quell codegen --target c99` computes them, without files; and the
// Q15 / Q31 code of `quell codegen --fixed-point` (the ℓ1 scaling of Jackson 1970,
// fixed_point_scaling.hpp) with its scaling and predicted error bound.
// python/quell/codegen.py re-exports it as quell.codegen.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/controller_realization.hpp"
#include "quell/codegen/fixed_point_emitter.hpp"
#include "quell/codegen/fixed_point_scaling.hpp"
#include "quell/codegen/float32_error_bound.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

codegen::ControllerRealization realize(const StateSpace& K, double Ts, const std::string& form,
                                       const std::string& method, double prewarp,
                                       double stability_margin) {
  return codegen::realize_controller(
      K, {.Ts = Ts,
          .discretization = {.method = parse_discretization(method), .prewarp_frequency = prewarp},
          .form = codegen::parse_realization_form(form),
          .stability_margin = stability_margin});
}

codegen::GeneratedCode c99(const codegen::ControllerRealization& r, const std::string& prefix,
                           const std::optional<Vector>& saturation,
                           const std::string& description) {
  return codegen::emit_c99(
      r, {.prefix = prefix, .saturation = saturation, .description = description});
}

codegen::FixedPointScaling scaling(const codegen::ControllerRealization& r,
                                   const std::string& format, double headroom,
                                   const std::optional<Vector>& input_range, Eigen::Index horizon) {
  return codegen::fixed_point_scaling(r, {.format = codegen::parse_fixed_point_format(format),
                                          .headroom = headroom,
                                          .input_range = input_range.value_or(Vector()),
                                          .horizon = horizon});
}

codegen::GeneratedCode fixed_c99(const codegen::ControllerRealization& r,
                                 const codegen::FixedPointScaling& s, const std::string& prefix,
                                 const std::optional<Vector>& saturation,
                                 const std::string& description) {
  return codegen::emit_fixed_point_c99(
      r, s, {.prefix = prefix, .saturation = saturation, .description = description});
}

}  // namespace

void bind_codegen(nb::module_& m) {
  nb::class_<codegen::ControllerRealization>(
      m, "ControllerRealization",
      "A discrete controller whose A is block diagonal (1x1 and 2x2 blocks: modal; balanced "
      "blocks), its coefficients fit for float32.")
      .def_ro("controller", &codegen::ControllerRealization::controller, "discrete StateSpace")
      .def_prop_ro(
          "form",
          [](const codegen::ControllerRealization& r) { return std::string(to_string(r.form)); },
          "'modal' or 'balanced'")
      .def_ro("blocks", &codegen::ControllerRealization::blocks, "sizes of A's diagonal blocks")
      .def_ro("integrating", &codegen::ControllerRealization::integrating,
              "per state: part of a marginal or unstable mode (held by the anti-windup)")
      .def_ro("continuous_poles", &codegen::ControllerRealization::continuous_poles)
      .def_ro("transformation_condition",
              &codegen::ControllerRealization::transformation_condition);
  m.def("realize_controller", &realize, "K"_a, "Ts"_a = 0.0, "form"_a = "modal",
        "method"_a = "tustin", "prewarp_frequency"_a = 0.0, "stability_margin"_a = 1e-3,
        nb::call_guard<nb::gil_scoped_release>(),
        "The controller K (continuous: discretized at Ts [s] by `method` 'tustin' | 'zoh' | "
        "'foh'; discrete: Ts 0 or its own) in the realization `form` 'modal' | 'balanced'. "
        "Raises InvalidArgument for Ts missing or >= pi/max|pole| (the message gives the "
        "largest), a discrete K at another Ts, an unknown form or method; NumericalError for "
        "an ill-conditioned modal basis (cond > 1e10: use 'balanced').");

  nb::class_<codegen::GeneratedCode>(m, "GeneratedCode",
                                     "C99 of one controller step: PREFIX.h and PREFIX.c as text.")
      .def_ro("prefix", &codegen::GeneratedCode::prefix)
      .def_ro("states", &codegen::GeneratedCode::states)
      .def_ro("measurements", &codegen::GeneratedCode::measurements)
      .def_ro("commands", &codegen::GeneratedCode::commands)
      .def_ro("Ts", &codegen::GeneratedCode::Ts, "s")
      .def_prop_ro(
          "precision",
          [](const codegen::GeneratedCode& c) { return std::string(to_string(c.precision)); },
          "'float32' | 'float64' | 'q15' | 'q31'")
      .def_ro("input_lsb", &codegen::GeneratedCode::input_lsb,
              "fixed point: y_l = Y_l * input_lsb[l] (empty for float)")
      .def_ro("output_lsb", &codegen::GeneratedCode::output_lsb,
              "fixed point: u_i = U_i * output_lsb[i] (empty for float)")
      .def_ro("header_name", &codegen::GeneratedCode::header_name)
      .def_ro("header", &codegen::GeneratedCode::header)
      .def_ro("source_name", &codegen::GeneratedCode::source_name)
      .def_ro("source", &codegen::GeneratedCode::source)
      .def_ro("multiply_adds", &codegen::GeneratedCode::multiply_adds, "emitted per step")
      .def_ro("additions", &codegen::GeneratedCode::additions)
      .def_ro("flops", &codegen::GeneratedCode::flops, "2 multiply_adds + additions")
      .def_ro("multiply_adds_needed", &codegen::GeneratedCode::multiply_adds_needed,
              "of a dense step: n^2 + n(p+m) + pm")
      .def_ro("coefficients", &codegen::GeneratedCode::coefficients)
      .def_ro("warnings", &codegen::GeneratedCode::warnings);
  m.def("emit_c99", &c99, "realization"_a, "prefix"_a = "quell_controller",
        "saturation"_a = nb::none(), "description"_a = "", nb::call_guard<nb::gil_scoped_release>(),
        "Portable C99 (no dynamic memory, <stdint.h> and <math.h> only) of the realization: "
        "prefix a C identifier; saturation one limit > 0 per command (None: no clamp and no "
        "anti-windup). Raises InvalidArgument for a bad prefix or saturation, or a coefficient "
        "beyond float32's range.");

  nb::class_<codegen::Float32ErrorBound>(
      m, "Float32ErrorBound",
      "max_k |u_float32[k] - u_double[k]| <= bound * max_k |y[k]|_inf over the horizon.")
      .def_ro("bound", &codegen::Float32ErrorBound::bound)
      .def_ro("per_command", &codegen::Float32ErrorBound::per_command)
      .def_ro("state_peak", &codegen::Float32ErrorBound::state_peak)
      .def_ro("horizon", &codegen::Float32ErrorBound::horizon, "samples actually summed")
      .def_ro("converged", &codegen::Float32ErrorBound::converged);
  m.def("float32_error_bound", &codegen::float32_error_bound, "realization"_a, "horizon"_a,
        nb::call_guard<nb::gil_scoped_release>(),
        "The first-order bound on the float32 step's command error per unit of measurement "
        "over `horizon` >= 1 samples (without saturation). Raises InvalidArgument.");

  nb::class_<codegen::FixedPointScaling>(
      m, "FixedPointScaling",
      "The Q15 / Q31 scaling of a realization: value = integer * 2^(e - fraction_bits) per "
      "state, input and output, the integer coefficient rows and the predicted error bound.")
      .def_prop_ro(
          "format",
          [](const codegen::FixedPointScaling& s) { return std::string(to_string(s.format)); },
          "'q15' | 'q31'")
      .def_ro("fraction_bits", &codegen::FixedPointScaling::fraction_bits)
      .def_ro("state_exponent", &codegen::FixedPointScaling::state_exponent, "e_j per state")
      .def_ro("input_exponent", &codegen::FixedPointScaling::input_exponent)
      .def_ro("output_exponent", &codegen::FixedPointScaling::output_exponent)
      .def_ro("state_lsb", &codegen::FixedPointScaling::state_lsb, "2^(e - F)")
      .def_ro("input_lsb", &codegen::FixedPointScaling::input_lsb)
      .def_ro("output_lsb", &codegen::FixedPointScaling::output_lsb)
      .def_ro("state_bound", &codegen::FixedPointScaling::state_bound, "peak |x_j|")
      .def_ro("output_bound", &codegen::FixedPointScaling::output_bound, "peak |u_i|")
      .def_ro("input_range", &codegen::FixedPointScaling::input_range)
      .def_ro("A", &codegen::FixedPointScaling::A, "integer rows of d = A x + B y")
      .def_ro("B", &codegen::FixedPointScaling::B)
      .def_ro("C", &codegen::FixedPointScaling::C, "integer rows of u = C x + D y")
      .def_ro("D", &codegen::FixedPointScaling::D)
      .def_ro("state_shift", &codegen::FixedPointScaling::state_shift)
      .def_ro("output_shift", &codegen::FixedPointScaling::output_shift)
      .def_ro("per_command", &codegen::FixedPointScaling::per_command,
              "predicted max |u_fixed - u_double| per command")
      .def_ro("bound", &codegen::FixedPointScaling::bound, "max of per_command")
      .def_ro("horizon", &codegen::FixedPointScaling::horizon, "samples of the sums");
  m.def("fixed_point_scaling", &scaling, "realization"_a, "format"_a = "q15", "headroom"_a = 1.0,
        "input_range"_a = nb::none(), "horizon"_a = 1000000,
        nb::call_guard<nb::gil_scoped_release>(),
        "The 'q15' | 'q31' scaling of a discrete realization for |y_l| <= input_range[l] (one "
        "per measurement or one for all; None: 1 each), bounds times headroom >= 1. Raises "
        "InvalidArgument for an unknown format, a bad range or headroom, and a controller that "
        "cannot be scaled (a marginal or unstable mode, sums not converged: the message names "
        "the states).");
  m.def("emit_fixed_point_c99", &fixed_c99, "realization"_a, "scaling"_a,
        "prefix"_a = "quell_controller", "saturation"_a = nb::none(), "description"_a = "",
        nb::call_guard<nb::gil_scoped_release>(),
        "Integer-only C99 of the realization in the scaling's Q format. Raises InvalidArgument as "
        "emit_c99, and for a scaling of another realization.");
}

}  // namespace quell::python
