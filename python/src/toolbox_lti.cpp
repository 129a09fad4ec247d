// The model conversions of the control toolbox (issue 18): d2c / d2d (include/quell/lti/d2c.hpp),
// exact c2d of delayed models and thiran (c2d_delay.hpp; Franklin, Powell & Workman §4.3.4),
// minreal (minreal.hpp, SLICOT TB01PD), and descriptor models E x' = A x + B u (MATLAB dss;
// descriptor_system.hpp, analysis/descriptor_analysis.hpp: DGGEV poles, SG03AD Gramians).
#include <fmt/format.h>
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/string_view.h>
#include <nanobind/stl/vector.h>

#include <string_view>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "quell/analysis/descriptor_analysis.hpp"
#include "quell/analysis/zero.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/c2d_delay.hpp"
#include "quell/lti/d2c.hpp"
#include "quell/lti/descriptor_system.hpp"
#include "quell/lti/minreal.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

D2cOptions d2c_options(std::string_view method, double prewarp) {
  return {.method = parse_discretization(method), .prewarp_frequency = prewarp};
}

// python-control's gram types: 'c', 'o' (the Gramians), 'cf', 'of' (their Cholesky factors).
Matrix descriptor_gram(const DescriptorSystem& sys, std::string_view type) {
  if (type == "c") return gram(sys, GramianType::controllability);
  if (type == "o") return gram(sys, GramianType::observability);
  if (type == "cf") return gram_factor(sys, GramianType::controllability);
  if (type == "of") return gram_factor(sys, GramianType::observability);
  throw InvalidArgument(
      fmt::format("DescriptorSystem.gram: type must be 'c', 'o', 'cf' or 'of', got '{}'", type));
}

void bind_conversions(nb::module_& m) {
  m.def(
      "d2c",
      [](const StateSpace& sys, std::string_view method, double prewarp) {
        return d2c(sys, d2c_options(method, prewarp));
      },
      "sys"_a, "method"_a = "zoh", "prewarp_frequency"_a = 0.0,
      nb::call_guard<nb::gil_scoped_release>(),
      "The continuous model whose c2d is sys (MATLAB d2c): 'zoh' through the principal matrix "
      "logarithm, 'tustin' by the inverse bilinear map (prewarp_frequency rad/s, 0: none). "
      "Raises InvalidArgument for a continuous sys or 'foh'; NumericalError naming a pole on the "
      "negative real axis or at 0 (zoh) or at z = -1 (tustin).");
  m.def(
      "d2d",
      [](const StateSpace& sys, double Ts, std::string_view method, double prewarp) {
        return d2d(sys, Ts, d2c_options(method, prewarp));
      },
      "sys"_a, "Ts"_a, "method"_a = "zoh", "prewarp_frequency"_a = 0.0,
      nb::call_guard<nb::gil_scoped_release>(),
      "sys resampled to the sample time Ts (MATLAB d2d): c2d(d2c(sys, method), Ts, method). "
      "Raises as d2c and c2d.");
  m.def(
      "_c2d_delayed",
      [](const StateSpace& sys, double Ts, double input_delay, double output_delay,
         std::vector<double> input_delays, std::vector<double> output_delays) {
        return c2d_delayed(sys, Ts,
                           {.input_delay = input_delay,
                            .output_delay = output_delay,
                            .input_delays = std::move(input_delays),
                            .output_delays = std::move(output_delays)});
      },
      "sys"_a, "Ts"_a, "input_delay"_a, "output_delay"_a, "input_delays"_a, "output_delays"_a,
      nb::call_guard<nb::gil_scoped_release>());
  m.def("thiran", &thiran, "tau"_a, "Ts"_a, nb::call_guard<nb::gil_scoped_release>(),
        "MATLAB thiran: the all-pass of order ceil(tau/Ts) with maximally flat group delay "
        "tau/Ts samples at low frequency (a whole number of samples: the exact z^-d). Raises "
        "InvalidArgument unless tau >= 0 and Ts > 0 are finite and tau/Ts <= 100.");
  m.def(
      "minreal", [](const StateSpace& sys, double tol) { return minreal(sys, tol); }, "sys"_a,
      "tol"_a = 0.0, nb::call_guard<nb::gil_scoped_release>(),
      "A minimal realization (SLICOT TB01PD, orthogonal staircase; MATLAB/python-control "
      "minreal on a state-space model): the uncontrollable and unobservable states removed, D, "
      "dt and signal names kept. tol: the rank decisions' bound (0: SLICOT's default); raises "
      "InvalidArgument for a negative tol.");
}

void bind_descriptor_system(nb::module_& m) {
  nb::class_<DescriptorSystem>(
      m, "DescriptorSystem",
      "A descriptor model E x' = A x + B u, y = C x + D u (dt > 0: E x[k+1] = A x[k] + B u[k]), "
      "E possibly singular (MATLAB dss). Checked as StateSpace, and E n x n and finite.")
      .def(nb::init<Matrix, Matrix, Matrix, Matrix, Matrix, double>(), "E"_a, "A"_a, "B"_a, "C"_a,
           "D"_a, "dt"_a = 0.0,
           "From E, A (n x n), B (n x m), C (p x n), D (p x m) and dt; quell.dss takes MATLAB's "
           "order (A, B, C, D, E). Raises InvalidArgument naming the matrix with a wrong size.")
      .def_prop_ro("E", &DescriptorSystem::E, "n x n")
      .def_prop_ro("A", &DescriptorSystem::A, "n x n")
      .def_prop_ro("B", &DescriptorSystem::B, "n x m")
      .def_prop_ro("C", &DescriptorSystem::C, "p x n")
      .def_prop_ro("D", &DescriptorSystem::D, "p x m")
      .def_prop_ro("dt", &DescriptorSystem::Ts)
      .def_prop_ro("nstates", &DescriptorSystem::nx)
      .def_prop_ro("ninputs", &DescriptorSystem::nu)
      .def_prop_ro("noutputs", &DescriptorSystem::ny)
      .def(
          "poles", [](const DescriptorSystem& sys) { return poles(sys).finite; },
          nb::call_guard<nb::gil_scoped_release>(),
          "The finite poles, eigenvalues of the pencil A - lambda E (LAPACK DGGEV); "
          "infinite_poles() counts the others. Raises NumericalError for a singular pencil.")
      .def(
          "infinite_poles", [](const DescriptorSystem& sys) { return poles(sys).infinite; },
          nb::call_guard<nb::gil_scoped_release>(), "The number of infinite poles (E singular).")
      .def("gram", &descriptor_gram, "type"_a, nb::call_guard<nb::gil_scoped_release>(),
           "Wc ('c': A X E^T + E X A^T + B B^T = 0) or Wo ('o': E^T Y E with A^T Y E + E^T Y A "
           "+ C^T C = 0), by SLICOT SG03AD, equal to the explicit form's Gramians; 'cf' / 'of': "
           "their upper triangular Cholesky factors R, W = R^T R (SLICOT SG03BD, as "
           "python-control's gram). Raises NumericalError for an unstable pencil or a singular "
           "E, InvalidArgument for another type.")
      .def(
          "zeros", [](const DescriptorSystem& sys) { return zero(sys).finite; },
          nb::call_guard<nb::gil_scoped_release>(),
          "The finite zeros, where [A - lambda E, B; C, D] loses rank (SLICOT AG08BD); equal "
          "to those of to_ss() when E is invertible.")
      .def(
          "infinite_zeros", [](const DescriptorSystem& sys) { return zero(sys).infinite; },
          nb::call_guard<nb::gil_scoped_release>(), "The number of infinite zeros (AG08BD).")
      .def(
          "freqresp",
          [](const DescriptorSystem& sys, double omega) { return freqresp(sys, omega); }, "omega"_a,
          nb::call_guard<nb::gil_scoped_release>(),
          "C (j omega E - A)^-1 B + D (discrete: z = exp(j omega dt)), p x m complex. Raises "
          "NumericalError at a pole, InvalidArgument for a negative omega.")
      .def("to_ss", &explicit_state_space, nb::call_guard<nb::gil_scoped_release>(),
           "The explicit StateSpace (E^-1 A, E^-1 B, C, D) (MATLAB ss(sys, 'explicit')). Raises "
           "InvalidArgument when E is singular to working precision.")
      .def("__repr__", [](const DescriptorSystem& s) {
        return fmt::format("DescriptorSystem(nstates={}, ninputs={}, noutputs={}, dt={})", s.nx(),
                           s.nu(), s.ny(), s.Ts());
      });
}

}  // namespace

void bind_toolbox_lti(nb::module_& m) {
  bind_conversions(m);
  bind_descriptor_system(m);
  // quell.zeros(sys) of a DescriptorSystem too (an overload of toolbox_analysis's), and zero.
  m.def(
      "zeros", [](const DescriptorSystem& sys) { return zero(sys).finite; }, "sys"_a,
      nb::call_guard<nb::gil_scoped_release>());
  m.attr("zero") = m.attr("zeros");
}

}  // namespace quell::python
