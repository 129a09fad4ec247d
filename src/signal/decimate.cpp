// Decimation (MATLAB decimate, 'fir'; Oppenheim & Schafer, Discrete-Time Signal Processing, 3rd
// ed., §4.6.1): fir1's lowpass at the new Nyquist frequency, zero-phase by filtfilt, then
// downsampling.
#include "quell/signal/decimate.hpp"

#include "quell/base/error.hpp"
#include "quell/signal/filter.hpp"
#include "quell/signal/fir1.hpp"

namespace quell {

Eigen::MatrixXd decimate(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Index factor,
                         const DecimateOptions& options) {
  require(factor >= 1, "decimate: the factor must be >= 1, got {}", factor);
  require(options.filter_order >= 1, "decimate: the filter order must be >= 1, got {}",
          options.filter_order);
  if (factor == 1) return x;
  const Eigen::VectorXd b = fir1(
      options.filter_order, Eigen::VectorXd::Constant(1, 1.0 / double(factor)), FirType::lowpass);
  const Eigen::MatrixXd filtered = filtfilt(b, Eigen::VectorXd::Ones(1), x);
  const Eigen::Index kept = (x.rows() + factor - 1) / factor;
  return filtered(Eigen::seqN(0, kept, factor), Eigen::all);
}

}  // namespace quell
