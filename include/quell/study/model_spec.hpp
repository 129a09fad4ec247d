// The model of a study (docs/case-file.md `model:`, and the plant options of `quell ss` and
// `quell transient`): a structure (.yaml: quell's FE model), a modal table (.csv) or CalculiX
// output (.dat), the input and output specs (docs/modal-state-space.md) and the modal damping;
// and how its modal model is built from it.
#pragma once

#include <string>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/modal/modal_damping.hpp"
#include "quell/modal/modal_model.hpp"
#include "quell/modal/plant_spec.hpp"

namespace quell::study {

struct ModelSpec {
  std::string source;                      // the structure, table or CalculiX file
  std::vector<std::string> inputs;         // input specs (parse_input_spec)
  std::vector<std::string> outputs;        // output specs (parse_output_spec)
  double zeta = 5e-5;                      // every mode (thesis section 3.3)
  std::vector<double> zeta_per_mode;       // one ratio per mode (instead of zeta)
  std::vector<double> rayleigh;            // [alpha, beta]: 2ζω = α + βω² (instead of zeta)
  Eigen::Index modes = 0;                  // 0: 20 for a structure, all of a table
  std::vector<std::string> dofs;           // table/CalculiX DOFs NAME=SOURCE
  std::vector<std::string> participation;  // table columns DIRECTION=COLUMN
  // a structure's joint values "NAME=VALUE,..." (fem::parse_pose); empty: the file's own
  std::string pose;
  // The joint variables whose hinges are free, "q2,q3" (the others locked; fem::with_free_joints);
  // "none": all locked; empty: the file's joints as written.
  std::string free_joints;
};

struct PlantSpecs {
  std::vector<InputSpec> inputs;
  std::vector<OutputSpec> outputs;
};

// The parsed and checked input and output specs; throws InvalidArgument as parse_input_spec,
// parse_output_spec and check_plant_specs.
PlantSpecs plant_specs(const ModelSpec& model);

// True for a structure file (.yaml, .yml), false for a modal table (.csv) or CalculiX output
// (.dat); throws InvalidArgument naming the file for any other extension.
bool is_structure(const ModelSpec& model);

// The structure file `model.source` at `model.pose` (fem::read_structure, fem::parse_pose,
// fem::structure_at_pose) with the joints `model.free_joints` free (fem::with_free_joints).
// Throws FileError as read_structure, InvalidArgument for a bad pose or joint name.
fem::Structure model_structure(const ModelSpec& model);

// A structure's lowest `modes` modes (default 20) at the DOFs the specs name, with the
// participation factors of the directions its supports fix. Throws as modal_analysis.
ModalModel structure_modes(const fem::FeModel& fe, const ModelSpec& model, const PlantSpecs& specs);
// The lowest `modes` modes of a modal table or CalculiX output (reads the file: FileError;
// InvalidArgument when the spec has a pose, which only a structure has).
ModalModel imported_modes(const ModelSpec& model);
// zeta, zeta_per_mode or rayleigh as modal damping.
ModalDamping modal_damping(const ModelSpec& model);
// rayleigh as Rayleigh damping (zero when not given); InvalidArgument unless it has 2 numbers.
RayleighDamping rayleigh_damping(const ModelSpec& model);

}  // namespace quell::study
