// The modal state-space model of thesis eqs. 3-32 to 3-35: states [q₁, q̇₁, q₂, q̇₂, …], A =
// blkdiag([0 1; −ωᵢ² −2ζᵢωᵢ]), B rows from the mode rows at the input DOFs (on the q̇ rows), C
// rows at the output DOFs (acceleration outputs give a D term), from quell's own FE modes or an
// imported modal table.
//
//   const ModalModel m = read_modal_table("examples/cantilever/cantilever_modes.csv");
//   const ModalPlant p = modal_state_space(m, {parse_input_spec("u=rot_L6")},
//                                          {parse_output_spec("y=tip_disp")},
//                                          ModalDamping::uniform(5e-5));
//   p.sys   // the 40-state model of thesis Appendix K
#pragma once

#include <Eigen/Core>
#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/modal/modal_damping.hpp"
#include "quell/modal/modal_model.hpp"
#include "quell/modal/plant_spec.hpp"

namespace quell {

struct ModalPlant {
  // States [q₁, q̇₁, …, q_N, q̇_N] (named q1, q1_dot, …), then for each base input with an
  // absolute displacement or velocity output the base motion [x_b, v_b] (named NAME_x, NAME_v).
  // Input groups "control" and "disturbance" (StateSpace::input_group) carry the roles.
  StateSpace sys;
  Eigen::Index rigid_modes = 0;  // modes with ω = 0 (the first 2·rigid_modes states)
  Eigen::Index base_states = 0;  // the trailing base-motion states (poles at 0)
};

// Inputs: a force/moment at a DOF gives b = the DOF's mode row, a torque pair the difference of
// the two rows, a base acceleration b = −modal.participation(direction). Outputs: absolute ones
// add the base motion modal.base_motion(direction, dof) (1 for a translation in the base
// direction by the DOF's address, 0 for a rotation or another direction): + a_b in D for
// accelerations, the base states x_b or v_b for displacements and velocities.
// Throws InvalidArgument naming the spec ("input 'TEXT': ..."): unknown DOF (with the valid
// ones), missing participation factors (with the directions the model carries), an absolute
// output under base excitation at a DOF whose name has no component, check_plant_specs, a
// per-mode damping of the wrong length.
ModalPlant modal_state_space(const ModalModel& modal, const std::vector<InputSpec>& inputs,
                             const std::vector<OutputSpec>& outputs, const ModalDamping& damping);

}  // namespace quell
