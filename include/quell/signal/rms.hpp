// RMS values and the model-comparison index of thesis eq. 3-47: the RMS of the difference between
// a model's response and the reference, normalized by the largest such RMS (the worst model = 1,
// as thesis Tables 3.4–3.6).
#pragma once

#include <Eigen/Core>

namespace quell {

// sqrt(Σ xᵢ² / N). Throws InvalidArgument for an empty or non-finite x.
double rms(const Eigen::Ref<const Eigen::VectorXd>& x);

// rms(a − b) (thesis eq. 3-47, "variable" = a − b). Throws InvalidArgument when the lengths
// differ (naming both) or a is empty.
double rms_difference(const Eigen::Ref<const Eigen::VectorXd>& a,
                      const Eigen::Ref<const Eigen::VectorXd>& b);

// values / max(values): the normalization of thesis Tables 3.4–3.6. Throws InvalidArgument for an
// empty vector, a negative or non-finite value, or all values 0.
Eigen::VectorXd normalized_by_max(const Eigen::VectorXd& values);

}  // namespace quell
