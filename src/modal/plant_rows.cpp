// Modal signal maps of plant specs (thesis eq. 3-33 to 3-35; base excitation as Chopra, Dynamics
// of Structures, 4th ed., section 13.1: modal load −Γ a_b, absolute = relative + base motion).
#include "plant_rows.hpp"

#include <fmt/format.h>

#include "quell/base/error.hpp"

namespace quell::detail {
namespace {

using Eigen::Index;

Eigen::RowVectorXd modal_input(const ModalModel& modal, const InputSpec& in) {
  switch (in.kind) {
    case InputKind::torque_pair:
      return modal.row(in.dofs.at(0)) - modal.row(in.dofs.at(1));
    case InputKind::base_acceleration:
      return -modal.participation(in.dofs.at(0));
    case InputKind::force:
      break;
  }
  return modal.row(in.dofs.at(0));
}

}  // namespace

Eigen::MatrixXd modal_input_rows(const ModalModel& modal, const std::vector<InputSpec>& inputs) {
  Eigen::MatrixXd b(modal.modes(), Index(inputs.size()));
  for (std::size_t j = 0; j < inputs.size(); ++j)
    b.col(Index(j)) = for_spec(fmt::format("input '{}'", to_string(inputs[j])), [&] {
                        return modal_input(modal, inputs[j]);
                      }).transpose();
  return b;
}

Eigen::MatrixXd modal_output_rows(const ModalModel& modal, const std::vector<OutputSpec>& outputs) {
  Eigen::MatrixXd c(Index(outputs.size()), modal.modes());
  for (std::size_t i = 0; i < outputs.size(); ++i)
    c.row(Index(i)) = for_spec(fmt::format("output '{}'", to_string(outputs[i])),
                               [&] { return modal.row(outputs[i].dof); });
  return c;
}

Eigen::MatrixXd base_motion_seen(const ModalModel& modal, const std::vector<InputSpec>& inputs,
                                 const std::vector<OutputSpec>& outputs) {
  Eigen::MatrixXd seen = Eigen::MatrixXd::Zero(Index(outputs.size()), Index(inputs.size()));
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = 0; j < inputs.size(); ++j)
      if (outputs[i].frame == OutputFrame::absolute &&
          inputs[j].kind == InputKind::base_acceleration)
        seen(Index(i), Index(j)) = for_spec(fmt::format("output '{}'", to_string(outputs[i])), [&] {
          return modal.base_motion(inputs[j].dofs.at(0), outputs[i].dof);
        });
  return seen;
}

std::vector<std::string> signal_names(const std::vector<InputSpec>& inputs) {
  std::vector<std::string> names;
  for (const auto& in : inputs) names.push_back(in.name);
  return names;
}

std::vector<std::string> signal_names(const std::vector<OutputSpec>& outputs) {
  std::vector<std::string> names;
  for (const auto& out : outputs) names.push_back(out.name);
  return names;
}

}  // namespace quell::detail
