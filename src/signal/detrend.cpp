// Least-squares constant or line removed from each column (MATLAB detrend; the line in the
// centred sample index, so slope and mean are uncoupled: Draper & Smith, Applied Regression
// Analysis, 3rd ed., §1.2).
#include "quell/signal/detrend.hpp"

#include "quell/base/error.hpp"

namespace quell {

Eigen::MatrixXd detrend(const Eigen::Ref<const Eigen::MatrixXd>& x, Trend trend) {
  require(x.size() > 0 && x.allFinite(), "detrend: the samples must be finite and not empty");
  require(trend == Trend::mean || x.rows() >= 2,
          "detrend: a linear trend needs at least 2 samples, got {}", x.rows());
  const Eigen::Index n = x.rows();
  const Eigen::RowVectorXd mean = x.colwise().mean();
  Eigen::MatrixXd result = x.rowwise() - mean;
  if (trend == Trend::linear) {
    const Eigen::VectorXd ramp =
        Eigen::VectorXd::LinSpaced(n, 0.0, double(n - 1)).array() - double(n - 1) / 2;
    const Eigen::RowVectorXd slope = ramp.transpose() * result / ramp.squaredNorm();
    result -= ramp * slope;
  }
  return result;
}

Trend parse_trend(const std::string& name) {
  if (name == "mean") return Trend::mean;
  require(name == "linear", "detrend: expected 'mean' or 'linear', got '{}'", name);
  return Trend::linear;
}

}  // namespace quell
