// The generalized plant of a robust-performance design for the μ-synthesis tests and benchmarks:
// quell::robust_performance_plant (the library's) and the weights the tests build for it.
// Header-only: the user links quell::robust.
#pragma once

#include "quell/robust/robust_performance_plant.hpp"

namespace quell::testing {

// The library's (quell/robust/robust_performance_plant.hpp), under the names the tests use.
using quell::PerformanceWeights;
using quell::robust_performance_plant;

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

}  // namespace quell::testing
