// The generalized plant of a robust-performance design (μ-synthesis tests and benchmarks) from an
// uncertain plant with inputs [w; d; u] and outputs [z; e; y] (quell::UncertainModel, Δ's channels
// w, z first): weights (constant or dynamic) on the performance outputs and the controls, and
// sensor noise,
//   inputs [w; d̃; n; u], outputs [z; We·e; Wu·u; y + Wn·n],   d = disturbance_scale·d̃,
// for Δ = diag(Δ_params, Δp), Δp a full complex (nd + ny)×(ne + nu) block [d̃; n] ← [We e; Wu u]
// (Skogestad & Postlethwaite 2005, §8.10: robust performance as robust stability with Δp).
// Header-only: the user links quell::robust.
#pragma once

#include "quell/lti/interconnect.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell::testing {

// Square weights: We ne × ne, Wu nu × nu, Wn ny × ny (StateSpace::gain of a diagonal for
// constant ones; quell::diagonal_weight of makeweight for dynamic ones).
struct PerformanceWeights {
  StateSpace We;  // on the performance outputs e
  StateSpace Wu;  // on the controls u
  StateSpace Wn;  // the sensor noise on the measurements y
  double disturbance_scale = 1.0;
};

// Constant weights, one per channel.
inline StateSpace diagonal_gain(const Vector& gains) {
  return StateSpace::gain(gains.asDiagonal().toDenseMatrix());
}

// A SISO weight with its states scaled so that each entry of B is ±1 (the same transfer function).
// makeweight's realization of the roll-off Wu has B = [3000; 67082]: hinfsyn's PBH test accepts it
// (tests/robust/test_roll_off_plant_pbh.cpp), but hinfsyn's γ on it is 1.9 % higher (24.93 against
// 24.47 on the 8-mode plant) and the D–K iterations that follow differ (order-2 scales: the
// nominal full plant unstable, Monte Carlo 199/200), so the μ design keeps this realization.
inline StateSpace unit_input_realization(const StateSpace& W) {
  const Vector t = W.B().col(0).cwiseAbs().cwiseInverse();  // x' = diag(t) x
  return StateSpace(t.asDiagonal() * W.A() * t.cwiseInverse().asDiagonal(), t.asDiagonal() * W.B(),
                    W.C() * t.cwiseInverse().asDiagonal(), W.D());
}

// P with R uncertainty channels w, z first (an UncertainModel's P, or one with more channels, a
// delay's: five_dof_uncertain.hpp), nd disturbances after w (the controls are the rest), ne
// performance outputs after z.
inline StateSpace robust_performance_plant(const StateSpace& P, Eigen::Index R, Eigen::Index nd,
                                           Eigen::Index ne, const PerformanceWeights& weights) {
  const Eigen::Index nu = weights.Wu.nu(), ny = weights.Wn.nu();
  const auto identity = [](Eigen::Index n) { return StateSpace::gain(Matrix::Identity(n, n)); };
  Matrix in = Matrix::Zero(R + nd + nu, R + nd + ny + nu);  // [w; d̃; n; u] → [w; d; u]
  in.topLeftCorner(R, R).setIdentity();
  in.block(R, R, nd, nd).diagonal().setConstant(weights.disturbance_scale);
  in.bottomRightCorner(nu, nu).setIdentity();
  Matrix out = Matrix::Zero(R + ne + nu + ny, R + ne + ny);  // [z; e; y] → [z; e; 0; y]
  out.topLeftCorner(R + ne, R + ne).setIdentity();
  out.bottomRightCorner(ny, ny).setIdentity();
  const StateSpace weigh_e =
      append(identity(R), append(weights.We, append(identity(nu), identity(ny))));
  Matrix pick = Matrix::Zero(nu + ny, R + nd + ny + nu);  // [w; d̃; n; u] → [u; n]
  pick.topRightCorner(nu, nu).setIdentity();
  pick.block(nu, R + nd, ny, ny).setIdentity();
  Matrix place = Matrix::Zero(R + ne + nu + ny, nu + ny);  // [Wu u; Wn n] → [0; 0; Wu u; Wn n]
  place.bottomRows(nu + ny).setIdentity();
  const StateSpace main = series(series(StateSpace::gain(in), P), StateSpace::gain(out));
  const StateSpace direct = series(series(StateSpace::gain(pick), append(weights.Wu, weights.Wn)),
                                   StateSpace::gain(place));
  return parallel(series(main, weigh_e), direct);
}

inline StateSpace robust_performance_plant(const UncertainModel& plant, Eigen::Index nd,
                                           Eigen::Index ne, const PerformanceWeights& weights) {
  return robust_performance_plant(plant.P, plant.perturbation_size(), nd, ne, weights);
}

}  // namespace quell::testing
