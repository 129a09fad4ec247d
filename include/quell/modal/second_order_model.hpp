// Second-order structural models (quell/lti/second_order_system.hpp) from quell's FE model or
// from modal data, for the inputs and outputs of plant_spec.hpp: the model the Newmark reference
// integrates, with exactly the signals of the modal state-space model.
#pragma once

#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/lti/second_order_system.hpp"
#include "quell/modal/modal_damping.hpp"
#include "quell/modal/modal_model.hpp"
#include "quell/modal/plant_spec.hpp"

namespace quell {

// Over the free DOFs of `fe`: K and M of the structure, C = fe.C (joint dampers) + α M + β K
// (Rayleigh). F: a force/moment is the DOF's functional, a torque pair functional(d1) −
// functional(d2), a base acceleration −base_inertia_load(fe, d) (−M r_d with the support
// coupling, participation.hpp). Absolute outputs see the base motion at translations in the
// base direction (by the address's component; a fixed DOF included). Throws InvalidArgument
// naming the spec for an unknown DOF (the DofMap's message), a torque pair whose DOFs coincide,
// or a base input in a direction no support fixes (the base is free: apply a force at the base
// DOF instead, as the thesis's 5-DOF model does).
SecondOrderSystem second_order_model(const fem::FeModel& fe, const std::vector<InputSpec>& inputs,
                                     const std::vector<OutputSpec>& outputs,
                                     const RayleighDamping& damping);

// Over the modal coordinates of `modal`: M = I, K = diag(ω²), C = diag(2ζω) of `damping`, F rows
// from the mode rows at the input DOFs (base inputs: −modal.participation(direction)), C rows at
// the output DOFs. Throws InvalidArgument for an unknown DOF (naming the valid ones) or a base
// input whose participation factors the model does not carry.
SecondOrderSystem second_order_model(const ModalModel& modal, const std::vector<InputSpec>& inputs,
                                     const std::vector<OutputSpec>& outputs,
                                     const ModalDamping& damping);

}  // namespace quell
