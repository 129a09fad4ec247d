#include "thesis_models.hpp"

#include <string>
#include <vector>

#include "modal/example_paths.hpp"
#include "quell/io/model_file.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"

namespace quell::testing {
namespace {

constexpr double kThesisZeta = 5e-5;  // thesis section 3.8

StateSpace plant(const ModalModel& modes, const std::vector<std::string>& in,
                 const std::vector<std::string>& out) {
  std::vector<InputSpec> inputs;
  for (const auto& text : in) inputs.push_back(parse_input_spec(text));
  std::vector<OutputSpec> outputs;
  for (const auto& text : out) outputs.push_back(parse_output_spec(text));
  return modal_state_space(modes, inputs, outputs, ModalDamping::uniform(kThesisZeta)).sys;
}

}  // namespace

StateSpace cantilever() { return read_model(example("cantilever/cantilever.json")); }

StateSpace two_link() {
  const ModalModel table = read_modal_table(example("two_link/twolink_modes.csv"));
  const ModalModel rigid = read_modal_table(example("two_link/twolink_rigid_appL.csv"));
  Eigen::MatrixXd rows = table.rows();
  rows.leftCols(2) = rigid.rows();
  return plant(ModalModel(table.omega(), table.dofs(), rows),
               {"hinge_rot", "L6_disp:disturbance", "middle_rot"}, {"tip_disp"});
}

StateSpace five_dof() {
  return plant(read_modal_table(example("five_dof/fivedof_modes.csv")),
               {"d=dof1:disturbance", "m2=dof6", "m3=dof7"}, {"tip=dof3"});
}

}  // namespace quell::testing
