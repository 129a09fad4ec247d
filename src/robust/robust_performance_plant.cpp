// The robust-performance plant (Skogestad & Postlethwaite 2005, §8.10): the weights and the noise
// wrapped around the uncertain plant by constant maps and series/parallel connections.
#include "quell/robust/robust_performance_plant.hpp"

#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

StateSpace identity(Index n) { return StateSpace::gain(Matrix::Identity(n, n)); }

void require_sizes(const StateSpace& P, Index R, Index nd, Index ne, const PerformanceWeights& w) {
  require(w.We.nu() == w.We.ny() && w.Wu.nu() == w.Wu.ny() && w.Wn.nu() == w.Wn.ny(),
          "robust_performance_plant: the weights are We {}x{}, Wu {}x{}, Wn {}x{} (expected "
          "square)",
          w.We.ny(), w.We.nu(), w.Wu.ny(), w.Wu.nu(), w.Wn.ny(), w.Wn.nu());
  require(R >= 0 && nd >= 0 && ne == w.We.nu() && P.nu() == R + nd + w.Wu.nu() &&
              P.ny() == R + ne + w.Wn.nu(),
          "robust_performance_plant: P has {} inputs and {} outputs (expected R + nd + nu = {} + "
          "{} + {} and R + ne + ny = {} + {} + {}, We of ne outputs)",
          P.nu(), P.ny(), R, nd, w.Wu.nu(), R, ne, w.Wn.nu());
}

}  // namespace

StateSpace robust_performance_plant(const StateSpace& P, Index R, Index nd, Index ne,
                                    const PerformanceWeights& weights) {
  require_sizes(P, R, nd, ne, weights);
  const Index nu = weights.Wu.nu(), ny = weights.Wn.nu();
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

StateSpace robust_performance_plant(const UncertainModel& plant, Index nd, Index ne,
                                    const PerformanceWeights& weights) {
  return robust_performance_plant(plant.P, plant.perturbation_size(), nd, ne, weights);
}

}  // namespace quell
