// quell ss MODAL_OR_STRUCTURE --inputs SPEC... --outputs SPEC... -o plant.mat: the modal
// state-space model (thesis eqs. 3-32 to 3-35) of a structure (quell's modal analysis), a CSV
// modal table or a CalculiX .dat output, for the plant specs of docs/modal-state-space.md.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "commands.hpp"
#include "plant_source.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/modal/modal_state_space.hpp"

namespace quell::cli {
namespace {

struct SsOptions {
  PlantSource plant;
  std::string output;
  bool json = false;
};

void run_ss(const SsOptions& options) {
  const PlantSpecs specs = plant_specs(options.plant);
  const ModalModel modes =
      is_structure(options.plant)
          ? structure_modes(fem::assemble(model_structure(options.plant)), options.plant, specs)
          : imported_modes(options.plant);
  const ModalPlant plant =
      modal_state_space(modes, specs.inputs, specs.outputs, modal_damping(options.plant));
  if (!options.output.empty()) write_model(plant.sys, options.output);
  if (options.json)
    return print_json({{"states", plant.sys.nx()},
                       {"inputs", plant.sys.input_names()},
                       {"outputs", plant.sys.output_names()},
                       {"rigid_modes", plant.rigid_modes},
                       {"base_states", plant.base_states},
                       {"frequencies_hz", json_vector(modes.frequencies_hz())}});
  fmt::print("ss: {} states ({} modes, {} rigid, {} base states), inputs {}, outputs {}{}\n",
             plant.sys.nx(), modes.modes(), plant.rigid_modes, plant.base_states,
             fmt::join(plant.sys.input_names(), ", "), fmt::join(plant.sys.output_names(), ", "),
             options.output.empty() ? "" : ", written to " + options.output);
}

}  // namespace

void add_ss_command(CLI::App& app) {
  auto options = std::make_shared<SsOptions>();
  CLI::App* ss = app.add_subcommand(
      "ss", "modal state-space model of a structure, a modal table or CalculiX output");
  add_plant_source_options(*ss, options->plant);
  ss->add_option("-o,--output", options->output, "model file to write (.mat or .json)");
  ss->add_flag("--json", options->json, "print a summary as one JSON object");
  ss->callback([options] { run_ss(*options); });
}

}  // namespace quell::cli
