// The pieces of the extension module quell._quell: one bind_* per area, each in its own file,
// called in dependency order by module.cpp. The bindings add no algorithm: each function calls the
// C++ library with the GIL released (nb::call_guard<nb::gil_scoped_release> or without_gil), and
// converts numpy arrays in and out (nanobind's Eigen casters; results are moved, not copied).
#pragma once

#include <nanobind/nanobind.h>

#include <utility>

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
// The sampled-data loop with the hardware: actuator and sensor files, HardwareLoop.
void bind_hardware(nb::module_& m);
// Controller code: realize_controller, emit_c99, float32_error_bound.
void bind_codegen(nb::module_& m);

}  // namespace quell::python
