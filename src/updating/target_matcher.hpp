// Pairing of update targets with computed modes (update_targets.hpp): by order, mode number, kind
// (classify_modes) or MAC (Allemang and Brown 1982; the assignment of pair_modes).
#pragma once

#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/updating/update_targets.hpp"

namespace quell::updating {

struct TargetPairs {
  std::vector<int> modes;                  // per target: its column of the solution
  std::vector<std::optional<double>> mac;  // per target: the pair's MAC (pairing mac)
};

class TargetMatcher {
 public:
  // Checks the targets against the assembled structure: the DOFs of the shapes (InvalidArgument
  // naming an unknown one), the target modes against `modes` computed with `rigid` rigid ones
  // (InvalidArgument: a target mode outside them or rigid, more targets than flexible modes).
  TargetMatcher(const UpdateTargets& targets, const fem::FeModel& fe, Eigen::Index modes,
                Eigen::Index rigid);

  // The pairs for a solution of `fe` (the same mesh as the constructor's). Throws NumericalError
  // naming the target that finds no mode.
  TargetPairs pair(const fem::FeModel& fe, const ModalSolution& solution) const;

  // The modes to compute: `requested` if > 0, else the default of UpdateOptions::modes.
  static Eigen::Index modes_to_compute(const UpdateTargets& targets, Eigen::Index requested,
                                       Eigen::Index rigid, Eigen::Index dofs);

 private:
  const UpdateTargets& targets_;
  Eigen::SparseMatrix<double> rows_;  // pairing mac: dofs × n, the DOF functionals
  Matrix shapes_;                     // pairing mac: dofs × targets
};

}  // namespace quell::updating
