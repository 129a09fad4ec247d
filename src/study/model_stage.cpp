// The model stage of a study: the structure assembled (quell/fem) and its lowest modes
// (quell::modal_analysis, thesis section 3.2) or a modal table imported, then the modal state
// space of the case's inputs and outputs (thesis section 3.4).
#include "quell/study/model_stage.hpp"

#include "quell/fem/structure.hpp"

namespace quell::study {

StudyModel model_stage(const ModelSpec& model) {
  PlantSpecs specs = plant_specs(model);
  std::optional<fem::FeModel> fe;
  if (is_structure(model)) fe = fem::assemble(model_structure(model));
  ModalModel modes = fe ? structure_modes(*fe, model, specs) : imported_modes(model);
  ModalPlant full = modal_state_space(modes, specs.inputs, specs.outputs, modal_damping(model));
  return {std::move(specs), std::move(fe), std::move(modes), std::move(full)};
}

}  // namespace quell::study
