// The thesis models of Appendices K, L, M for the tests, from the repository's examples.
#pragma once

#include <string>
#include <vector>

#include "quell/lti/second_order_system.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/modal/modal_model.hpp"

namespace quell::testing {

// examples/cantilever/cantilever.json: 40 states, input rot_L6, output tip_disp.
StateSpace cantilever();

// The 2L2JM modal table (examples/two_link/twolink_modes.csv) with Appendix L's rigid basis
// (twolink_rigid_appL.csv, examples/two_link/README.md) in its first two columns. Throws
// InvalidArgument if the two files' rigid frequencies differ.
ModalModel appendix_l_modes();

// 2L2JM (Appendix L): 40 states from appendix_l_modes(); inputs joint-1 torque, disturbance
// force at L/6, joint-2 torque; output the tip. ζ = 5e-5.
StateSpace two_link();

// 2L2JM over the first `modes` modes of twolink_modes.csv (the table the H∞ designs use,
// thesis_designs.hpp) as a second-order model (M = I, K = diag(ω²), ζ = 5e-5): inputs d
// (disturbance force at L/6), tau1 (joint 1), tau2 (joint 2); the outputs of the specs given
// (e.g. "tip=tip_disp", "theta1=hinge_rot", "theta2=middle_rot": the joint angles the steppers
// count, docs/hinf-designs.md). For uncertain payloads and stiffnesses
// (quell::uncertain_second_order).
SecondOrderSystem two_link_second_order(Eigen::Index modes,
                                        const std::vector<std::string>& output_specs);

// 5-DOF arm (Appendix M): 60 states from examples/five_dof; inputs d = dof1 (disturbance),
// m2 = dof6, m3 = dof7; output tip = dof3. ζ = 5e-5.
StateSpace five_dof();

// 5-DOF arm over the first `modes` modes of fivedof_modes.csv as a second-order model (M = I,
// K = diag(ω²), ζ = 5e-5): inputs d = dof1 (disturbance), m2 = dof6, m3 = dof7; the outputs of
// the specs given (e.g. "tip=dof3", "base=dof1"). For uncertain payloads, frequencies and damping
// (quell::uncertain_second_order).
SecondOrderSystem five_dof_second_order(Eigen::Index modes,
                                        const std::vector<std::string>& output_specs);

}  // namespace quell::testing
