// The generalized plant of a robust-performance design (μ-synthesis tests and benchmarks) from an
// uncertain plant with inputs [w; d; u] and outputs [z; e; y] (quell::UncertainModel, Δ's channels
// w, z first): constant weights on the performance outputs and the controls, and sensor noise,
//   inputs [w; d̃; n; u], outputs [z; We·e; Wu·u; y + Wn·n],   d = disturbance_scale·d̃,
// for Δ = diag(Δ_params, Δp), Δp a full complex (nd + ny)×(ne + nu) block [d̃; n] ← [We e; Wu u]
// (Skogestad & Postlethwaite 2005, §8.10: robust performance as robust stability with Δp).
// Header-only: the user links quell::robust.
#pragma once

#include "quell/lti/interconnect.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell::testing {

struct PerformanceWeights {
  Vector We;  // per performance output e
  Vector Wu;  // per control u
  Vector Wn;  // per measurement y
  double disturbance_scale = 1.0;
};

// nd disturbances after w (the controls are the rest), ne performance outputs after z.
inline StateSpace robust_performance_plant(const UncertainModel& plant, Eigen::Index nd,
                                           Eigen::Index ne, const PerformanceWeights& weights) {
  const Eigen::Index R = plant.perturbation_size();
  const Eigen::Index nu = weights.Wu.size(), ny = weights.Wn.size();
  Matrix in = Matrix::Zero(R + nd + nu, R + nd + ny + nu);  // [w; d̃; n; u] → [w; d; u]
  in.topLeftCorner(R, R).setIdentity();
  in.block(R, R, nd, nd).diagonal().setConstant(weights.disturbance_scale);
  in.bottomRightCorner(nu, nu).setIdentity();
  Matrix out = Matrix::Zero(R + ne + nu + ny, R + ne + ny);  // [z; e; y] → [z; We e; 0; y]
  out.topLeftCorner(R, R).setIdentity();
  out.block(R, R, ne, ne).diagonal() = weights.We;
  out.bottomRightCorner(ny, ny).setIdentity();
  Matrix direct = Matrix::Zero(R + ne + nu + ny, R + nd + ny + nu);  // Wu·u and Wn·n
  direct.block(R + ne, R + nd + ny, nu, nu).diagonal() = weights.Wu;
  direct.block(R + ne + nu, R + nd, ny, ny).diagonal() = weights.Wn;
  return parallel(series(StateSpace::gain(in), series(plant.P, StateSpace::gain(out))),
                  StateSpace::gain(direct));
}

}  // namespace quell::testing
