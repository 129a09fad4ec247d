// The thesis models of Appendices K, L, M (quell_test/thesis_models.hpp): thesis eqs. 3-32 to
// 3-35 on the example modal tables.
#include "quell_test/thesis_models.hpp"

#include "quell/base/error.hpp"
#include "quell/io/model_file.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/modal/second_order_model.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/spec_lists.hpp"

namespace quell::testing {
namespace {

constexpr double kThesisZeta = 5e-5;  // thesis section 3.8

}  // namespace

StateSpace cantilever() { return read_model(example("cantilever/cantilever.json")); }

ModalModel appendix_l_modes() {
  const ModalModel table = read_modal_table(example("two_link/twolink_modes.csv"));
  const ModalModel rigid = read_modal_table(example("two_link/twolink_rigid_appL.csv"));
  require(rigid.omega() == table.omega().head(2),
          "twolink_rigid_appL.csv: rigid frequencies differ from twolink_modes.csv's first two");
  Eigen::MatrixXd rows = table.rows();
  rows.leftCols(2) = rigid.rows();
  return ModalModel(table.omega(), table.dofs(), rows);
}

StateSpace two_link() {
  return modal_state_space(appendix_l_modes(),
                           inputs({"hinge_rot", "L6_disp:disturbance", "middle_rot"}),
                           outputs({"tip_disp"}), ModalDamping::uniform(kThesisZeta))
      .sys;
}

SecondOrderSystem two_link_second_order(Eigen::Index modes,
                                        const std::vector<std::string>& output_specs) {
  const ModalModel all = read_modal_table(example("two_link/twolink_modes.csv"));
  const ModalModel first(all.omega().head(modes), all.dofs(), all.rows().leftCols(modes));
  return second_order_model(first,
                            inputs({"d=L6_disp:disturbance", "tau1=hinge_rot", "tau2=middle_rot"}),
                            outputs(output_specs), ModalDamping::uniform(kThesisZeta));
}

StateSpace five_dof() {
  return modal_state_space(read_modal_table(example("five_dof/fivedof_modes.csv")),
                           inputs({"d=dof1:disturbance", "m2=dof6", "m3=dof7"}),
                           outputs({"tip=dof3"}), ModalDamping::uniform(kThesisZeta))
      .sys;
}

SecondOrderSystem five_dof_second_order(Eigen::Index modes,
                                        const std::vector<std::string>& output_specs) {
  const ModalModel all = read_modal_table(example("five_dof/fivedof_modes.csv"));
  const ModalModel first(all.omega().head(modes), all.dofs(), all.rows().leftCols(modes));
  return second_order_model(first, inputs({"d=dof1:disturbance", "m2=dof6", "m3=dof7"}),
                            outputs(output_specs), ModalDamping::uniform(kThesisZeta));
}

}  // namespace quell::testing
