// Private to the signal module: the ideal piecewise-constant response that fir1 designs for.
#pragma once

#include <Eigen/Core>

namespace quell::detail {

// Band j (0..m) spans [edges(j), edges(j + 1)] of the normalized frequency (1 = Nyquist) with
// gain gains(j) ∈ {0, 1}; edges(0) = 0, edges(m + 1) = 1.
struct FirBands {
  Eigen::VectorXd edges;
  Eigen::VectorXd gains;
};

// Octave signal 1.4's fir2(n, f, m, [], 2, window) for the bands (frequency sampling, see
// FirMethod::octave_frequency_sampling), multiplied by `window` (n + 1 points).
Eigen::VectorXd octave_frequency_sampling(Eigen::Index order, const FirBands& bands,
                                          const Eigen::VectorXd& window);

}  // namespace quell::detail
