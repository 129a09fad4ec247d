// Subspace identification of a discrete state-space model from input and output records
// (MATLAB n4sid): N4SID (Van Overschee & De Moor, Automatica 30, 1994) or MOESP (Verhaegen &
// Dewilde, Int. J. Control 56, 1992), through SLICOT IB01AD/IB01BD.
#pragma once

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

// u (samples × m) and y (samples × l) sampled together at Ts. Throws InvalidArgument for Ts ≤ 0,
// records too short for the block rows (samples ≥ 2(m + l + 1)s − 1; the message names the
// minimum), or the errors of subspace_identification; NumericalError as it.
IdentifiedModel n4sid(const Matrix& u, const Matrix& y, double Ts,
                      const N4sidOptions& options = {});

}  // namespace quell
