// The generalized plant of a robust-performance design (Skogestad & Postlethwaite,
// "Multivariable Feedback Control", 2nd ed. 2005, §8.10: robust performance as robust stability
// with a full complex performance block Δp): from a plant with uncertainty channels w, z and
// inputs [w; d; u], outputs [z; e; y] (an UncertainModel's P, the M–Δ plant of a cover, or one
// with more channels), weights (constant or dynamic) on the performance outputs and the controls,
// and sensor noise,
//   inputs [w; d̃; n; u], outputs [z; We·e; Wu·u; y + Wn·n],   d = disturbance_scale·d̃,
// for Δ = diag(Δ_uncertainty, Δp), Δp a full complex (nd + ny)×(ne + nu) block [d̃; n] ← [We e;
// Wu u]: the plant musyn takes.
#pragma once

#include "quell/lti/state_space.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell {

// Square weights: We ne × ne, Wu nu × nu, Wn ny × ny (StateSpace::gain of a diagonal for
// constant ones; quell::diagonal_weight of makeweight for dynamic ones).
struct PerformanceWeights {
  StateSpace We;  // on the performance outputs e
  StateSpace Wu;  // on the controls u
  StateSpace Wn;  // the sensor noise on the measurements y
  double disturbance_scale = 1.0;
};

// P with R uncertainty channels w, z first, nd disturbances after w (the controls are the rest,
// Wu.nu() of them), ne performance outputs after z (the measurements the rest, Wn.nu()). Throws
// InvalidArgument when P's inputs are not R + nd + Wu.nu() or its outputs not R + ne + Wn.nu(),
// or a weight is not square.
StateSpace robust_performance_plant(const StateSpace& P, Eigen::Index R, Eigen::Index nd,
                                    Eigen::Index ne, const PerformanceWeights& weights);

// The same for an uncertain model: R = plant.perturbation_size().
StateSpace robust_performance_plant(const UncertainModel& plant, Eigen::Index nd, Eigen::Index ne,
                                    const PerformanceWeights& weights);

}  // namespace quell
