// The signal maps of plant specs over modal coordinates, shared by the modal state-space model
// and the modal second-order model so that both see exactly the same signals.
#pragma once

#include <fmt/format.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/modal/modal_model.hpp"
#include "quell/modal/plant_spec.hpp"

namespace quell::detail {

// `resolve()` with an InvalidArgument re-thrown naming the spec `what` ("input 'TEXT'").
template <class Resolve>
auto for_spec(const std::string& what, Resolve resolve) {
  try {
    return resolve();
  } catch (const InvalidArgument& error) {
    throw InvalidArgument(fmt::format("{}: {}", what, error.what()));
  }
}

// modes × inputs: the modal load b of each input, q̈ = … + b u (force: the DOF's row; torque
// pair: the difference of the two rows; base acceleration: −Γ of its direction). Throws
// InvalidArgument "input 'SPEC': ..." (unknown DOF, missing participation factors).
Eigen::MatrixXd modal_input_rows(const ModalModel& modal, const std::vector<InputSpec>& inputs);

// outputs × modes: the mode rows at the output DOFs. Throws "output 'SPEC': ...".
Eigen::MatrixXd modal_output_rows(const ModalModel& modal, const std::vector<OutputSpec>& outputs);

// outputs × inputs: the base translation an absolute output sees per unit motion of each base
// input (ModalModel::base_motion); 0 for relative outputs and other inputs.
Eigen::MatrixXd base_motion_seen(const ModalModel& modal, const std::vector<InputSpec>& inputs,
                                 const std::vector<OutputSpec>& outputs);

std::vector<std::string> signal_names(const std::vector<InputSpec>& inputs);
std::vector<std::string> signal_names(const std::vector<OutputSpec>& outputs);

}  // namespace quell::detail
