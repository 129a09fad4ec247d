// The 2L2JM with issue 19's uncertainty, for the robust tests and benchmarks: a tip payload of
// 0–0.2 kg (the pattern φ_tip φ_tipᵀ in the mass-normalized modal coordinates, φ_tip the first
// output row) and the hinge-2 stiffness, mode 2's ω₂² = 1 (rad/s)² ± 50 % (the nearly free hinge
// of twolink_modes.csv's rigid basis). Header-only: the user links quell::robust.
#pragma once

#include "quell/control/augw.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell_test/robust_performance_plant.hpp"
#include "quell_test/thesis_models.hpp"

namespace quell::testing {

inline UncertainModel uncertain_two_link(const SecondOrderSystem& arm) {
  const Matrix tip = arm.Cd.row(0);
  const Vector mode2 = Vector::Unit(arm.n(), 1);
  return uncertain_second_order(arm, {{.parameter = uncertain_range("payload", 0.0, 0.0, 0.2),
                                       .target = AffineTarget::mass,
                                       .pattern = tip.transpose() * tip},
                                      {.parameter = uncertain_range("k2", 1.0, 0.5, 1.5),
                                       .target = AffineTarget::stiffness,
                                       .pattern = mode2 * mode2.transpose()}});
}

inline constexpr const char* kTwoLinkBlocks = "-1,0;-1,0;4,3";

// The robust-performance plant of the first `modes` modes, tip and joint angles measured:
// Δ = diag(δ_payload, δ_k2, Δp), Δp [d̃; n] ← [250·tip; 0.5·τ] (4 mm of tip per 10 N; 2 N·m),
// noise 10 µm on the tip and 1e-4 rad on the angles; 3 measurements, 2 controls.
inline StateSpace two_link_performance_plant(Eigen::Index modes) {
  return robust_performance_plant(
      uncertain_two_link(two_link_second_order(
          modes, {"e=tip_disp", "tip=tip_disp", "theta1=hinge_rot", "theta2=middle_rot"})),
      1, 1,
      {.We = diagonal_gain(Vector::Constant(1, 250.0)),
       .Wu = diagonal_gain(Vector::Constant(2, 0.5)),
       .Wn = diagonal_gain((Vector(3) << 1e-5, 1e-4, 1e-4).finished()),
       .disturbance_scale = 10.0});
}

// The same with a roll-off weight Wu on each torque and the tip weighted 250 /m:
// Δp [d̃; n] ← [250·tip; Wu τ].
inline StateSpace two_link_roll_off_plant(Eigen::Index modes, const StateSpace& Wu) {
  return robust_performance_plant(
      uncertain_two_link(two_link_second_order(
          modes, {"e=tip_disp", "tip=tip_disp", "theta1=hinge_rot", "theta2=middle_rot"})),
      1, 1,
      {.We = diagonal_gain(Vector::Constant(1, 250.0)),
       .Wu = diagonal_weight({Wu, Wu}),
       .Wn = diagonal_gain((Vector(3) << 1e-5, 1e-4, 1e-4).finished()),
       .disturbance_scale = 10.0});
}

// With the weight of today's mixed-sensitivity designs (docs/hinf-designs.md), Wu =
// makeweight(0.05, 300 rad/s, 500, order 2) in unit_input_realization. Its D–K design is the μ
// design of docs/robust.md.
inline StateSpace two_link_roll_off_plant(Eigen::Index modes) {
  return two_link_roll_off_plant(
      modes, unit_input_realization(makeweight_geometric_mean(0.05, 300.0, 500.0, 2)));
}

}  // namespace quell::testing
