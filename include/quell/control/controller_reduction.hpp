// Reduction of a controller for the real-time loop: the unstable or marginal part split off
// (SLICOT TB01KD, quell::spectral_separation), the stable part reduced by balanced truncation or
// balanced singular perturbation (matched DC gain, quell::balred), the split-off part
// re-attached unchanged (Zhou, Doyle & Glover, Robust and Optimal Control, 1996, §7.2 and §19.1;
// MATLAB balred on an unstable model).
//
//   const ControllerReduction r = reduce_controller(K, {.order = 8});
//   r.controller   // 8 states: the split-off part first, then the balanced ones
//   r.error_bound  // ‖K − r.controller‖∞ ≤ 2 Σ discarded σ of the stable part
//
// Reduction does not preserve closed-loop stability: check the reduced controller on the
// full-order plant (quell::analyze_loop in loop_analysis.hpp) before using it.
#pragma once

#include <optional>

#include "quell/lti/state_space.hpp"
#include "quell/reduction/modred.hpp"

namespace quell {

struct ControllerReductionOptions {
  ModredMethod method = ModredMethod::match_dc;
  // States of the reduced controller, the split-off part included (as MATLAB balred counts
  // the unstable part); or the smallest order whose bound 2·Σ(discarded σ) ≤ tol. Exactly one.
  std::optional<Eigen::Index> order;
  std::optional<double> tol;
  // Poles with Re λ ≥ −stability_margin [rad/s] are split off and kept: time constants of
  // 1000 s and more are as marginal as rigid modes (quell::RigidSelection's tolerance).
  double stability_margin = 1e-3;
};

struct ControllerReduction {
  StateSpace controller;              // signals (names, input groups) of the input controller
  Eigen::Index split_off_states = 0;  // the unstable/marginal part, kept exactly
  Vector hsv;                         // Hankel singular values of the stable part, descending
  double error_bound = 0.0;           // 2·Σ discarded σ: bounds ‖K − K_r‖∞
  std::optional<Eigen::Index> rounded_from;  // the order asked for, when it split a pair
};

// A continuous controller (any number of inputs and outputs). Throws InvalidArgument for a
// discrete controller, neither or both of order and tol, an order below the split-off part or
// above the controller's states, a negative or non-finite margin; NumericalError when the two
// parts cannot be separated (TB01KD) or A₂₂ is singular (match_dc).
ControllerReduction reduce_controller(const StateSpace& controller,
                                      const ControllerReductionOptions& options);

}  // namespace quell
