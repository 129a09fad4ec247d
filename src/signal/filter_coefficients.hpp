// Private to the signal module: the building blocks that filter and filtfilt share.
#pragma once

#include <Eigen/Core>

namespace quell::detail {

// b and a divided by a(0) and zero-padded to n = max(len a, len b).
struct NormalizedFilter {
  Eigen::VectorXd b;
  Eigen::VectorXd a;
};

// Checks b and a (non-empty, finite, a(0) ≠ 0; InvalidArgument) and normalizes them.
NormalizedFilter normalized_filter(const Eigen::VectorXd& b, const Eigen::VectorXd& a);

// Filters x in place (direct form II transposed) from the state z (n − 1), left in z at the end.
// Throws NumericalError when the output overflows (an unstable filter).
void filter_in_place(const NormalizedFilter& f, Eigen::Ref<Eigen::VectorXd> x,
                     Eigen::Ref<Eigen::VectorXd> z);

// The steady state of a constant unit input (see filter_steady_state).
Eigen::VectorXd steady_state(const NormalizedFilter& f);

}  // namespace quell::detail
