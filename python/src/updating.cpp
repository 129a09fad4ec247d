// FE model updating (include/quell/updating/model_updating.hpp; Friswell & Mottershead 1995,
// ch. 7): chosen structure parameters with bounds fitted to measured natural frequencies by
// Ceres' bounded least squares with analytic eigenvalue sensitivities, as `quell update` fits
// them, with the parameters' identifiability and the updated structure.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "bindings.hpp"
#include "quell/fem/structure.hpp"
#include "quell/fem/structure_parameter.hpp"
#include "quell/updating/model_updating.hpp"
#include "quell/updating/update_targets.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

using Bound = std::tuple<std::string, double, double>;  // path, lower, upper

UpdateResult update(const fem::Structure& s, const std::filesystem::path& targets_file,
                    const std::vector<Bound>& parameters, Eigen::Index modes, int max_iterations) {
  std::vector<ParameterBounds> bounds;
  for (const auto& [path, lower, upper] : parameters)
    bounds.push_back({fem::parse_structure_parameter(s, path), lower, upper});
  const UpdateTargets targets = read_update_targets(targets_file);
  UpdateOptions options;
  options.modes = modes;
  options.max_iterations = max_iterations;
  return update_structure(s, bounds, targets, options);
}

}  // namespace

void bind_updating(nb::module_& m) {
  nb::class_<ParameterFit>(m, "ParameterFit", "A fitted structure parameter.")
      .def_ro("path", &ParameterFit::path, "canonical, e.g. materials.steel.E")
      .def_ro("initial", &ParameterFit::initial)
      .def_ro("fitted", &ParameterFit::fitted)
      .def_ro("lower", &ParameterFit::lower)
      .def_ro("upper", &ParameterFit::upper)
      .def_ro("log_scaled", &ParameterFit::log_scaled)
      .def_ro("at_bound", &ParameterFit::at_bound);
  nb::class_<TargetFit>(m, "TargetFit", "A target frequency and its paired mode, in Hz.")
      .def_ro("target", &TargetFit::target)
      .def_ro("weight", &TargetFit::weight)
      .def_ro("initial", &TargetFit::initial)
      .def_ro("fitted", &TargetFit::fitted)
      .def_ro("mode", &TargetFit::mode, "1-based, rigid modes counted")
      .def_ro("mac", &TargetFit::mac)
      .def_prop_ro("error", &TargetFit::error, "(fitted - target) / target");
  nb::class_<UpdateResult>(m, "UpdateResult", "The fit of `update`.")
      .def_ro("structure", &UpdateResult::structure, "the input with the fitted values")
      .def_ro("parameters", &UpdateResult::parameters)
      .def_ro("targets", &UpdateResult::targets)
      .def_ro("sensitivity", &UpdateResult::sensitivity, "targets x parameters at the fit")
      .def_ro("singular_values", &UpdateResult::singular_values, "identifiability, descending")
      .def_ro("directions", &UpdateResult::directions)
      .def_ro("iterations", &UpdateResult::iterations)
      .def_ro("converged", &UpdateResult::converged)
      .def_ro("stop_reason", &UpdateResult::stop_reason)
      .def_ro("initial_cost", &UpdateResult::initial_cost)
      .def_ro("final_cost", &UpdateResult::final_cost);
  m.def("update", &update, "structure"_a, "targets"_a, "parameters"_a, "modes"_a = 0,
        "max_iterations"_a = 50, nb::call_guard<nb::gil_scoped_release>(),
        "Fits the structure's parameters [(path, lower, upper), ...] (materials.NAME.E, "
        "sections.NAME.A, joints.NAME.stiffness, springs[i].stiffness, masses[i].m, ...) to the "
        "target frequencies of the targets file (docs/update-targets.md), as `quell update`. "
        "Raises InvalidArgument naming an unknown path or bad bounds, FileError for a bad "
        "targets file.");
}

}  // namespace quell::python
