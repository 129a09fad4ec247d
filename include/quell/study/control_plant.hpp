// The plant a study's controller sees (docs/case-file.md `controller:`): every plant input → the
// measured output (or that output minus the same quantity at another DOF), then more outputs;
// the modes that no output sees removed exactly.
#pragma once

#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/modal/modal_model.hpp"
#include "quell/modal/plant_spec.hpp"
#include "quell/study/model_spec.hpp"

namespace quell::study {

// The modes (state pairs q_k, q̇_k, k < modes, of a modal plant) whose output columns are exactly
// zero: they do not change the input-output map and are removed exactly (a modal A is block
// diagonal, so truncating them is exact). `sys` itself when there are none.
StateSpace without_unseen_modes(const StateSpace& sys, Eigen::Index modes);

// `full` is the modal plant of `model` (modal_state_space of `modes` with `specs`). The result
// has every input of `full` (its groups kept) and the outputs [output; extra] where `output` is
// the output named `output` of `specs`, or, for a non-empty `relative_to` (a DOF of `modes`),
// that output minus the same quantity at `relative_to` (named OUTPUT_rel); without relative_to
// and extra it is the subsystem of `full`. Throws InvalidArgument naming controller.output when
// `output` is not an output of `specs`, and as modal_state_space for a bad DOF.
StateSpace control_plant(const ModelSpec& model, const ModalModel& modes, const PlantSpecs& specs,
                         const StateSpace& full, const std::string& output,
                         const std::string& relative_to, const std::vector<OutputSpec>& extra);

// The output of `specs` named `output` and, for a non-empty `relative_to`, the same quantity at
// that DOF (named OUTPUT_base): control_plant's first output is the first, or the first minus the
// second (OUTPUT_rel). Throws InvalidArgument naming controller.output for an unknown `output`.
std::vector<OutputSpec> performance_output_specs(const PlantSpecs& specs, const std::string& output,
                                                 const std::string& relative_to);

// The output specs (of `specs`) named `names`, in that order: the controller's more measured
// outputs. Throws InvalidArgument naming controller.measured for a name `specs` does not have.
std::vector<OutputSpec> measured_output_specs(const PlantSpecs& specs,
                                              const std::vector<std::string>& names);

}  // namespace quell::study
