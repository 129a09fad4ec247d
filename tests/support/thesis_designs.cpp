// The Must-show designs of issue 8 (quell_test/thesis_designs.hpp): the weights and plants of
// docs/hinf-designs.md (thesis sections 4.2 to 4.4).
#include "quell_test/thesis_designs.hpp"

#include <utility>

#include "quell/control/augw.hpp"
#include "quell/control/controller_reduction.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/lqg.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/control/noisy_plant.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/reduction/modred.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/spec_lists.hpp"
#include "quell_test/thesis_disturbance.hpp"

namespace quell::testing {
namespace {

constexpr double kDuration = 1.0;  // s of each HIL run
// The 5-DOF controller's reduced order: measured on the 58-state plant sampled at 1 ms, orders
// 12–14 keep the loop stable, 11 rounds up to 12, 10 and below leave it unstable.
constexpr Eigen::Index kFiveDofOrder = 12;

StateSpace bmdc(const StateSpace& full, Eigen::Index order) {
  ReductionOptions options{.method = ReductionMethod::match_dc, .order = order};
  options.compute_hinf_error = false;
  return reduce(full, options).sys;
}

HinfResult mixed_sensitivity(const StateSpace& P, const StateSpace& Ws, const StateSpace& Wu) {
  return hinfsyn(augw(P, Ws, diagonal_weight({Wu, Wu}), std::nullopt), 1, 2);
}

}  // namespace

ThesisDesign cantilever_lqg() {
  const ModalModel modes = read_modal_table(example("cantilever/cantilever_modes.csv"));
  const StateSpace plant = modal_state_space(modes, inputs({"d=rot_L6:disturbance", "u=rot_L6"}),
                                             outputs({"tip=tip_disp"}), ModalDamping::uniform(0.02))
                               .sys;
  const StateSpace control_plant(plant.A(), plant.B().rightCols(1), plant.C(), Matrix::Zero(1, 1));
  const StateSpace reduced = bmdc(control_plant, 4);
  const QuadraticWeights w =
      output_weights(reduced, Matrix::Constant(1, 1, 1e7), Matrix::Constant(1, 1, 1.0));
  const LqgDesign design = lqg(reduced, {.Q = w.Q,
                                         .R = w.R,
                                         .N = w.N,
                                         .Qn = Matrix::Constant(1, 1, 1.0),
                                         .Rn = Matrix::Constant(1, 1, 1e-10)});
  const double Ts = 1e-4;
  return {.name = "cantilever_lqg",
          .plant = plant,
          .signals = {.disturbances = {0}, .controls = {1}, .measured = {0}, .performance = {0}},
          .controller = design.controller,
          .Ts = Ts,
          .d = held_uniform_disturbance(10.0, 5e-4, Ts, kDuration).d};
}

ThesisDesign two_link_hinf() {
  const ModalModel modes = read_modal_table(example("two_link/twolink_modes.csv"));
  const StateSpace plant =
      modal_state_space(modes,
                        inputs({"tau1=hinge_rot", "d=L6_disp:disturbance", "tau2=middle_rot"}),
                        outputs({"tip=tip_disp"}), ModalDamping::uniform(5e-5))
          .sys;
  const StateSpace P = noisy_plant(
      bmdc(plant, 8),
      {.disturbances = {1}, .controls = {0, 2}, .measured = {0}, .disturbance_scale = 10.0},
      makeweight_geometric_mean(1e-5, 400.0, 1.0));
  const HinfResult h =
      mixed_sensitivity(P, weight_gain(250.0), makeweight_geometric_mean(0.05, 300.0, 500.0, 2));
  const double Ts = 5e-5;
  return {.name = "two_link_hinf",
          .plant = plant,
          .signals = {.disturbances = {1}, .controls = {0, 2}, .measured = {0}, .performance = {0}},
          .controller = h.K,
          .Ts = Ts,
          .d = held_uniform_disturbance(10.0, 0.01, Ts, kDuration).d};
}

namespace {

// The tip relative to the base (dof3 − dof1) with mode 1, which it does not see, removed: 58
// states, inputs [d, m2, m3].
StateSpace five_dof_relative_plant() {
  const ModalModel modes = read_modal_table(example("five_dof/fivedof_modes.csv"));
  const StateSpace absolute =
      modal_state_space(modes, inputs({"d=dof1:disturbance", "m2=dof6", "m3=dof7"}),
                        outputs({"tip=dof3", "base=dof1"}), ModalDamping::uniform(5e-5))
          .sys;
  Matrix difference(1, 2);
  difference << 1.0, -1.0;
  return modred(series(absolute, StateSpace::gain(difference)), {0, 1}, ModredMethod::truncate)
      .with_output_names({"tip_rel"})
      .with_input_groups(absolute.input_groups());
}

constexpr double kFiveDofForce = 2000.0;  // N, the disturbance range [−2, 2] kN

ThesisDesign five_dof_design(std::string name, const StateSpace& plant, const StateSpace& K) {
  const double Ts = 1e-3;
  return {.name = std::move(name),
          .plant = plant,
          .signals = {.disturbances = {0}, .controls = {1, 2}, .measured = {0}, .performance = {0}},
          .controller = K,
          .Ts = Ts,
          .d = held_uniform_disturbance(kFiveDofForce, 0.01, Ts, kDuration).d};
}

}  // namespace

ThesisDesign five_dof_hinf(bool reduced) {
  const StateSpace plant = five_dof_relative_plant();
  const StateSpace P = noisy_plant(bmdc(plant, 10),
                                   {.disturbances = {0},
                                    .controls = {1, 2},
                                    .measured = {0},
                                    .disturbance_scale = kFiveDofForce},
                                   makeweight_geometric_mean(1e-5, 150.0, 1.0));
  const HinfResult h =
      mixed_sensitivity(P, weight_gain(2e4), makeweight_geometric_mean(0.01, 70.0, 1000.0, 2));
  const StateSpace K = reduced ? reduce_controller(h.K, {.order = kFiveDofOrder}).controller : h.K;
  return five_dof_design(reduced ? "five_dof_hinf" : "five_dof_hinf_full", plant, K);
}

ThesisDesign five_dof_full_plant_hinf() {
  const StateSpace plant = five_dof_relative_plant();
  Matrix scale = Matrix::Identity(3, 3);
  scale(0, 0) = kFiveDofForce;
  const StateSpace G = series(StateSpace::gain(scale), plant)
                           .with_input_groups({{"control", {1, 2}}, {"disturbance", {0}}});
  const StateSpace Wu = makeweight_geometric_mean(1e-4, 400.0, 1000.0, 2);
  const StateSpace P =
      augw(G, weight_gain(2e6), diagonal_weight({Wu, Wu}), std::nullopt, {.sensor_noise = 1e-5});
  return five_dof_design("five_dof_full_plant_hinf", plant, hinfsyn(P, 1, 2).K);
}

}  // namespace quell::testing
