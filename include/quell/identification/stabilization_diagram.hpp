// Stabilization diagram (Peeters & De Roeck, "Stochastic system identification for operational
// modal analysis: a review", J. Dyn. Sys. Meas. Control 123, 2001, §5; Ewins, Modal Testing,
// 2nd ed., §4.3.7): models identified (subspace identification or ERA) at increasing orders, each
// pole classified stable in frequency, damping and shape (MAC) against the nearest pole of the
// previous order, and the physical modes selected as the poles stable over most orders.
#pragma once

#include <span>
#include <vector>

#include "quell/identification/modal_parameters.hpp"
#include "quell/identification/n4sid.hpp"

namespace quell {

// The usual criteria of modal testing (Peeters & De Roeck §5).
inline constexpr double kStableFrequencyTol = 0.01;  // relative change of the natural frequency
inline constexpr double kStableDampingTol = 0.05;    // relative change of the damping ratio
inline constexpr double kStableMac = 0.98;           // MAC of the shapes at least this
inline constexpr double kSelectionFraction = 0.5;    // stable at more than half the orders

struct StabilizationCriteria {
  double frequency_tol = kStableFrequencyTol;
  double damping_tol = kStableDampingTol;
  double mac = kStableMac;
  double selection_fraction = kSelectionFraction;
};

struct StabilizationPole {
  IdentifiedMode mode;
  bool stable_frequency = false;  // against the previous order's pole nearest in frequency
  bool stable_damping = false;
  bool stable_shape = false;
  bool stable() const { return stable_frequency && stable_damping && stable_shape; }
};

struct StabilizationOrder {
  Eigen::Index order = 0;
  std::vector<StabilizationPole> poles;  // the modes of the model of this order
};

struct SelectedMode {
  IdentifiedMode mode;  // the median (in frequency) of its stable poles
  Eigen::Index stable_orders = 0;
};

struct StabilizationDiagram {
  Eigen::Index block_rows = 0;  // the same at every order
  std::vector<StabilizationOrder> orders;
  std::vector<SelectedMode> selected;  // sorted by frequency
};

// Models of orders min_order..max_order (1 ≤ min_order < max_order) from u (samples × m) and
// y (samples × l) at Ts by n4sid with `options` (method, block rows; the block rows default to
// those of max_order, the same at every order). The first order has no predecessor, so none of
// its poles is stable. A mode is selected when decaying (ζ > 0) and stable at more than
// selection_fraction of the max_order − min_order orders that have a predecessor; stable poles
// within frequency_tol of each other are the same mode. Throws InvalidArgument for orders out of
// these bounds or criteria outside (0, 1], and as n4sid (max_order above what the data allow);
// NumericalError as n4sid.
StabilizationDiagram stabilization_diagram(const Matrix& u, const Matrix& y, double Ts,
                                           Eigen::Index min_order, Eigen::Index max_order,
                                           const N4sidOptions& options = {},
                                           const StabilizationCriteria& criteria = {});

// The same from several experiments (n4sid of experiments), the data compressed once for all
// orders (n4sid_orders).
StabilizationDiagram stabilization_diagram(std::span<const Matrix> u, std::span<const Matrix> y,
                                           double Ts, Eigen::Index min_order,
                                           Eigen::Index max_order, const N4sidOptions& options = {},
                                           const StabilizationCriteria& criteria = {});

// The same from the Markov parameters of an impulse response or a free decay (era.hpp): the
// eigensystem realizations of orders min_order..max_order from one SVD of the Hankel matrix of
// `rows` block rows (era_orders; 0: era's default, half the parameters), block_rows those rows.
// Throws InvalidArgument as the others for the orders and criteria, and as era_orders.
StabilizationDiagram era_stabilization_diagram(const std::vector<Matrix>& markov, double Ts,
                                               Eigen::Index min_order, Eigen::Index max_order,
                                               Eigen::Index rows = 0,
                                               const StabilizationCriteria& criteria = {});

}  // namespace quell
