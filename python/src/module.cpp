// The extension module quell._quell (nanobind, W. Jakob et al., https://nanobind.readthedocs.io):
// the C++ library of quell as Python functions and classes. The package python/quell/ re-exports
// it with python-control's names and argument conventions.
#include "bindings.hpp"

NB_MODULE(_quell, m) {
  m.doc() =
      "quell's C++ library (state-space models, analysis, reduction, control, signals, "
      "structures); import it through the package `quell`.";
  quell::python::bind_errors(m);
  quell::python::bind_lti(m);
  quell::python::bind_io(m);
  quell::python::bind_analysis(m);
  quell::python::bind_simulation(m);
  quell::python::bind_reduction(m);
  quell::python::bind_control(m);
  quell::python::bind_signal(m);
  quell::python::bind_structures(m);
  quell::python::bind_study(m);
  quell::python::bind_toolbox_analysis(m);
  quell::python::bind_toolbox_lti(m);
  quell::python::bind_toolbox_control(m);
  quell::python::bind_hardware(m);
  quell::python::bind_codegen(m);
  quell::python::bind_robust(m);
  quell::python::bind_identification(m);
  quell::python::bind_sweep(m);
  quell::python::bind_updating(m);
  quell::python::bind_schedule(m);
}
