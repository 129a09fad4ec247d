// Root mean square and the normalized RMS index of thesis eq. 3-47 (section 3.9).
#include "quell/signal/rms.hpp"

#include <cmath>

#include "quell/base/error.hpp"

namespace quell {

double rms(const Eigen::Ref<const Eigen::VectorXd>& x) {
  require(x.size() > 0, "rms: the signal is empty");
  require(x.allFinite(), "rms: the signal holds a non-finite sample");
  // Scaled by the largest magnitude: no overflow for huge samples, no underflow for tiny ones.
  const double scale = x.cwiseAbs().maxCoeff();
  if (scale == 0.0) return 0.0;
  return scale * std::sqrt((x / scale).squaredNorm() / static_cast<double>(x.size()));
}

double rms_difference(const Eigen::Ref<const Eigen::VectorXd>& a,
                      const Eigen::Ref<const Eigen::VectorXd>& b) {
  require(a.size() == b.size(), "rms difference: the signals have {} and {} samples", a.size(),
          b.size());
  return rms(a - b);
}

Eigen::VectorXd normalized_by_max(const Eigen::VectorXd& values) {
  require(values.size() > 0, "normalized RMS: no values");
  require(values.allFinite() && values.minCoeff() >= 0.0,
          "normalized RMS: values must be finite and ≥ 0");
  const double worst = values.maxCoeff();
  require(worst > 0.0, "normalized RMS: every value is 0 (all models equal the reference)");
  return values / worst;
}

}  // namespace quell
