// The pieces of the extension module quell._quell: one bind_* per area, each in its own file,
// called in dependency order by module.cpp. The bindings add no algorithm: each function calls the
// C++ library with the GIL released (nb::call_guard<nb::gil_scoped_release> or without_gil), and
// converts numpy arrays in and out (nanobind's Eigen casters; results are moved, not copied).
#pragma once

#include <nanobind/nanobind.h>

#include <string_view>
#include <utility>

#include "quell/reduction/modred.hpp"

namespace quell::python {

namespace nb = nanobind;

// Runs f() with the GIL released (other Python threads run meanwhile) and returns its result,
// for the functions that build Python objects (arrays, tuples) from a C++ result afterwards.
template <class F>
auto without_gil(F&& f) {
  nb::gil_scoped_release released;
  return std::forward<F>(f)();
}

// quell.Error and its subclasses InvalidArgument (ValueError), FileError (OSError),
// NumericalError (ArithmeticError), and the translation of the C++ exceptions into them.
void bind_errors(nb::module_& m);
// StateSpace, TimeSeries-free model I/O (load_model, save_model), c2d.
void bind_lti(nb::module_& m);
void bind_io(nb::module_& m);
// poles, dcgain, freqresp, bode, sigma, norms, Gramians.
void bind_analysis(nb::module_& m);
// lsim, impulse, step, initial.
void bind_simulation(nb::module_& m);
// hsvd, balreal, balred.
void bind_reduction(nb::module_& m);
// lqr, lqe, lqg, makeweight, augw, hinfsyn, mixsyn.
void bind_control(nb::module_& m);
// welch, csd, tfestimate, fir1.
void bind_signal(nb::module_& m);
// Structures (fem) and modal analysis and modal state-space models (modal).
void bind_structures(nb::module_& m);
// The study pipeline from a case file and its report (run_study, StudyResult).
void bind_study(nb::module_& m);
// The control toolbox (issue 18): margins, zeros, damp, ctrb/obsv (toolbox_analysis.cpp); d2c,
// d2d, delayed c2d, thiran, minreal, DescriptorSystem (toolbox_lti.cpp); place, h2syn, the
// Lyapunov and Sylvester equations, balred of unstable and weighted (toolbox_control.cpp).
void bind_toolbox_analysis(nb::module_& m);
void bind_toolbox_lti(nb::module_& m);
void bind_toolbox_control(nb::module_& m);

// Gives a bound result class numpy's __array__ protocol: np.asarray(result) is its `field` (the
// principal matrix, as python-control returns it bare), the other attributes stay reachable.
template <class T>
void def_array_of(nb::class_<T>& cls, const char* field) {
  using namespace nb::literals;
  cls.def(
      "__array__",
      [field](nb::handle self, nb::handle dtype, nb::handle /*copy*/) {
        return nb::module_::import_("numpy").attr("asarray")(self.attr(field), dtype);
      },
      "dtype"_a = nb::none(), "copy"_a = nb::none());
}

// Gives a bound result class tuple unpacking, `a, b = result`, of the named attributes (the
// python-control return order of the function that produces it).
template <class T, class... Names>
void def_unpacking(nb::class_<T>& cls, Names... names) {
  cls.def("__iter__",
          [names...](nb::handle self) { return nb::iter(nb::make_tuple(self.attr(names)...)); });
}

// python-control's balred methods: 'matchdc' (singular perturbation) and 'truncate'; raises
// InvalidArgument for another (reduction.cpp).
ModredMethod parse_balred_method(std::string_view method);
// The sampled-data loop with the hardware: actuator and sensor files, HardwareLoop.
void bind_hardware(nb::module_& m);
// Controller code: realize_controller, emit_c99, float32_error_bound, fixed_point_scaling,
// emit_fixed_point_c99.
void bind_codegen(nb::module_& m);
// Robust analysis: mussv, robstab, uncertain second-order plants, wcgain.
void bind_robust(nb::module_& m);
// Identification: n4sid, era, modal_parameters, stabilization_diagram.
void bind_identification(nb::module_& m);
// Sweeps of a case file's study over a grid (_sweep; quell.study.sweep).
void bind_sweep(nb::module_& m);
// FE model updating (update, UpdateResult; quell.fem.update).
void bind_updating(nb::module_& m);
// Gain schedules: read_schedule, scheduled_controller_at, discretize_schedule.
void bind_schedule(nb::module_& m);

}  // namespace quell::python
