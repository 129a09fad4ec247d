// The plant a subcommand works on, shared by `quell ss` and `quell transient`: a structure
// (.yaml: quell's FE model), a modal table (.csv) or CalculiX output (.dat), the input and
// output specs (docs/modal-state-space.md) and the damping options.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/modal/modal_damping.hpp"
#include "quell/modal/modal_model.hpp"
#include "quell/modal/plant_spec.hpp"

namespace quell::cli {

struct PlantSource {
  std::string source;
  std::vector<std::string> inputs, outputs;
  double zeta = 5e-5;  // thesis section 3.3
  std::vector<double> zeta_per_mode;
  std::vector<double> rayleigh;
  Eigen::Index modes = 0;  // 0: 20 for a structure, all of a table
  std::vector<std::string> dofs;
  std::vector<std::string> participation;
  CLI::Option* zeta_option = nullptr;  // to tell an explicit --zeta from the default
};

// Registers MODAL_OR_STRUCTURE, --inputs, --outputs, --zeta, --zeta-per-mode, --rayleigh,
// --modes, --dofs and --participation on `command`.
void add_plant_source_options(CLI::App& command, PlantSource& plant);

struct PlantSpecs {
  std::vector<InputSpec> inputs;
  std::vector<OutputSpec> outputs;
};
// The parsed and checked --inputs and --outputs.
PlantSpecs plant_specs(const PlantSource& plant);

// True for a structure file (.yaml, .yml), false for a modal table (.csv) or CalculiX output
// (.dat); throws InvalidArgument naming the file for any other extension.
bool is_structure(const PlantSource& plant);

// A structure's lowest --modes modes (default 20) at the DOFs the specs name, with the
// participation factors of the directions its supports fix.
ModalModel structure_modes(const fem::FeModel& fe, const PlantSource& plant,
                           const PlantSpecs& specs);
// The lowest --modes modes of a modal table or CalculiX output.
ModalModel imported_modes(const PlantSource& plant);
// --zeta, --zeta-per-mode or --rayleigh as modal damping.
ModalDamping modal_damping(const PlantSource& plant);
// --rayleigh ALPHA,BETA (zero when not given).
RayleighDamping rayleigh_damping(const PlantSource& plant);

}  // namespace quell::cli
