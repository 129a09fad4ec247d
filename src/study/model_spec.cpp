// The modal model of a study's model spec: quell::modal_analysis of a structure (the lowest
// modes, thesis section 3.2) with the participation factors of its fixed directions, or a modal
// table / CalculiX .dat import; the damping as uniform, per-mode or Rayleigh ratios (thesis
// section 3.3).
#include "quell/study/model_spec.hpp"

#include <algorithm>
#include <filesystem>

#include "quell/base/error.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/joint_state.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/participation.hpp"

namespace quell::study {
namespace {

namespace fs = std::filesystem;

constexpr Eigen::Index kStructureModes = 20;  // the thesis's models keep 20 modes

// The DOF addresses the specs name, each once, in order.
std::vector<std::string> named_dofs(const PlantSpecs& specs) {
  std::vector<std::string> names;
  const auto add = [&](const std::string& dof) {
    if (std::find(names.begin(), names.end(), dof) == names.end()) names.push_back(dof);
  };
  for (const auto& in : specs.inputs)
    if (in.kind != InputKind::base_acceleration)
      for (const auto& dof : in.dofs) add(dof);
  for (const auto& out : specs.outputs) add(out.dof);
  return names;
}

}  // namespace

PlantSpecs plant_specs(const ModelSpec& plant) {
  PlantSpecs specs;
  for (const auto& text : plant.inputs) specs.inputs.push_back(parse_input_spec(text));
  for (const auto& text : plant.outputs) specs.outputs.push_back(parse_output_spec(text));
  check_plant_specs(specs.inputs, specs.outputs);
  return specs;
}

bool is_structure(const ModelSpec& plant) {
  const std::string extension = fs::path(plant.source).extension().string();
  require(extension == ".yaml" || extension == ".yml" || extension == ".csv" || extension == ".dat",
          "{}: expected a structure (.yaml, .yml), a modal table (.csv) or CalculiX output "
          "(.dat), got the extension '{}'",
          plant.source, extension);
  return extension == ".yaml" || extension == ".yml";
}

fem::Structure model_structure(const ModelSpec& model) {
  fem::Structure structure = fem::read_structure(model.source);
  if (!model.pose.empty())
    structure = fem::structure_at_pose(structure, fem::parse_pose(structure, model.pose));
  if (model.free_joints.empty()) return structure;
  std::vector<std::string> free;
  for (std::size_t start = 0; model.free_joints != "none" && start <= model.free_joints.size();) {
    const std::size_t comma =
        std::min(model.free_joints.find(',', start), model.free_joints.size());
    free.push_back(model.free_joints.substr(start, comma - start));
    start = comma + 1;
  }
  return fem::with_free_joints(structure, free);
}

ModalModel structure_modes(const fem::FeModel& fe, const ModelSpec& plant,
                           const PlantSpecs& specs) {
  const Eigen::Index modes =
      std::min(plant.modes == 0 ? kStructureModes : plant.modes, fe.dofs.size());
  const ModalSolution solution = modal_analysis(fe, {.modes = modes});
  return with_participation(modal_model(solution, fe.dofs, named_dofs(specs)), fe, solution);
}

ModalModel imported_modes(const ModelSpec& plant) {
  require(plant.pose.empty() && plant.free_joints.empty(),
          "{}: a pose or free joints ('{}{}') need a structure file with joint variables, not a "
          "modal table",
          plant.source, plant.pose, plant.free_joints);
  std::vector<DofSource> dofs;
  for (const auto& text : plant.dofs) dofs.push_back(parse_dof_source(text));
  const fs::path file = plant.source;
  ModalTableOptions table{.dofs = dofs};
  for (const auto& text : plant.participation) {
    const DofSource column = parse_dof_source(text);  // DIRECTION=COLUMN
    table.participation[column.name] = column.source;
  }
  const ModalModel imported = file.extension() == ".dat" ? read_calculix_dat(file, {.dofs = dofs})
                                                         : read_modal_table(file, table);
  return modal_model(imported, imported.dofs(), plant.modes);
}

ModalDamping modal_damping(const ModelSpec& plant) {
  if (!plant.zeta_per_mode.empty())
    return ModalDamping::per_mode(Eigen::Map<const Eigen::VectorXd>(
        plant.zeta_per_mode.data(), Eigen::Index(plant.zeta_per_mode.size())));
  if (!plant.rayleigh.empty()) return ModalDamping::rayleigh(rayleigh_damping(plant));
  return ModalDamping::uniform(plant.zeta);
}

RayleighDamping rayleigh_damping(const ModelSpec& plant) {
  if (plant.rayleigh.empty()) return {};
  require(plant.rayleigh.size() == 2, "rayleigh damping: expected [alpha, beta], got {} numbers",
          plant.rayleigh.size());
  return {.alpha = plant.rayleigh[0], .beta = plant.rayleigh[1]};
}

}  // namespace quell::study
