// The thesis models of Appendices K, L, M for the tests, from the repository's examples.
#pragma once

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

// 5-DOF arm (Appendix M): 60 states from examples/five_dof; inputs d = dof1 (disturbance),
// m2 = dof6, m3 = dof7; output tip = dof3. ζ = 5e-5.
StateSpace five_dof();

}  // namespace quell::testing
