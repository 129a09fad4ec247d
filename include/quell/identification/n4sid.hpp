// Subspace identification of a discrete state-space model from input and output records
// (MATLAB n4sid): N4SID (Van Overschee & De Moor, Automatica 30, 1994) or MOESP (Verhaegen &
// Dewilde, Int. J. Control 56, 1992), through SLICOT IB01AD/IB01BD.
#pragma once

#include <span>
#include <vector>

#include "quell/linalg/subspace_identification.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

struct N4sidOptions {
  SubspaceMethod method = SubspaceMethod::n4sid;
  Eigen::Index order = 0;       // states; 0: the largest logarithmic gap of the singular values
  Eigen::Index block_rows = 0;  // s of the block Hankel matrices (> order); 0: max(2·order, 10),
                                // or 15 with an automatic order, capped by the samples
};

struct IdentifiedModel {
  StateSpace model;        // discrete, sample time Ts
  Vector singular_values;  // l·s values that show the order, descending
  Eigen::Index order = 0;
};

// The block rows s that n4sid uses for `samples` samples of m inputs and l outputs: the options'
// block_rows, or max(2·order, 10) (15 for an automatic order) capped by the samples, at least 2.
// Throws InvalidArgument for block_rows < 0 and for an order the automatic rows cannot reach
// ("order N is larger than the data allow: ... at most K states", K = s − 1 with s =
// (samples + 1)/(2(m + l + 1))).
Eigen::Index n4sid_block_rows(const N4sidOptions& options, Eigen::Index samples, Eigen::Index m,
                              Eigen::Index l);

// u (samples × m) and y (samples × l) sampled together at Ts. Throws InvalidArgument for Ts ≤ 0,
// a constant input column ("input J is constant (...): it is not persistently exciting"), the
// errors of n4sid_block_rows, records too short for the block rows
// (samples ≥ 2(m + l + 1)s − 1; the message names the minimum), or the errors of
// subspace_identification; NumericalError as it.
IdentifiedModel n4sid(const Matrix& u, const Matrix& y, double Ts,
                      const N4sidOptions& options = {});

// Several experiments: u[e] (samples_e × m) and y[e] (samples_e × l) sampled together at Ts in
// each, the experiments not connected in time (SLICOT IB01AD's sequential data batches): one
// model of them all; an input may be constant in some experiments (one shaker at a time), not in
// all. The block rows follow from the total samples; each experiment needs at least 2s. Throws
// as n4sid of one record, and InvalidArgument for experiments of different column counts or
// too short ("experiment E has N samples, expected at least 2s = ...").
IdentifiedModel n4sid(std::span<const Matrix> u, std::span<const Matrix> y, double Ts,
                      const N4sidOptions& options = {});

// The models of orders min_order..max_order (1 ≤ min_order ≤ max_order) from one compression of
// the data (IB01AD once, IB01BD per order), all with the block rows of max_order: what a
// stabilization diagram needs. Throws as n4sid (for max_order), and InvalidArgument for orders
// outside these bounds.
std::vector<IdentifiedModel> n4sid_orders(std::span<const Matrix> u, std::span<const Matrix> y,
                                          double Ts, Eigen::Index min_order, Eigen::Index max_order,
                                          const N4sidOptions& options = {});

}  // namespace quell
