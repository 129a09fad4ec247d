// The plant a subcommand works on, shared by `quell ss` and `quell transient`: the study
// module's model spec (quell/study/model_spec.hpp: a structure, a modal table or CalculiX output,
// the input and output specs, the damping) given as command-line options.
#pragma once

#include <CLI/CLI.hpp>

#include "quell/study/model_spec.hpp"

namespace quell::cli {

struct PlantSource : study::ModelSpec {
  CLI::Option* zeta_option = nullptr;  // to tell an explicit --zeta from the default
};

// Registers MODAL_OR_STRUCTURE, --inputs, --outputs, --zeta, --zeta-per-mode, --rayleigh,
// --modes, --dofs, --participation, --pose and --free-joints on `command`.
void add_plant_source_options(CLI::App& command, PlantSource& plant);

using study::imported_modes;
using study::is_structure;
using study::modal_damping;
using study::model_structure;
using study::plant_specs;
using study::PlantSpecs;
using study::rayleigh_damping;
using study::structure_modes;

}  // namespace quell::cli
