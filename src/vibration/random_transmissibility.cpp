// Random displacement transmissibility from time series: thesis eq. 2-7, Td = √(PSD_EE/PSD_base)
// with Welch's PSDs of the mean-removed signals (Appendix F), and the H1 estimate
// Pxy/Pxx with the coherence (J. S. Bendat, A. G. Piersol, Random Data, 4th ed., 9.1.1).
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/vibration/transmissibility.hpp"

namespace quell {

RandomTransmissibility random_transmissibility(const Eigen::Ref<const Eigen::VectorXd>& x,
                                               const Eigen::Ref<const Eigen::VectorXd>& y,
                                               const WelchOptions& options) {
  require(x.size() == y.size(),
          "random transmissibility: the base has {} samples, the response {}; expected equal",
          x.size(), y.size());
  require(x.size() > 0, "random transmissibility: the signals are empty");
  Matrix xy(x.size(), 2);
  xy.col(0) = x.array() - x.mean();
  xy.col(1) = y.array() - y.mean();
  const Spectrum p = welch(xy, options);
  const TransferEstimate h = tfestimate(xy.col(0), xy.col(1), options);
  Eigen::Index kept = 0;
  RandomTransmissibility r{Vector(p.f.size()), Vector(p.f.size()), Vector(p.f.size()),
                           Vector(p.f.size())};
  for (Eigen::Index k = 0; k < p.f.size(); ++k) {
    const double pxx = p.psd(k, 0);
    if (!(pxx > 0.0)) continue;
    r.f_hz(kept) = p.f(k);
    r.td(kept) = std::sqrt(p.psd(k, 1) / pxx);
    r.h1(kept) = std::abs(h.h(k));
    r.coherence(kept) = h.coherence(k);
    ++kept;
  }
  require(kept > 0, "random transmissibility: the base signal has no power at any frequency");
  r.f_hz.conservativeResize(kept);
  r.td.conservativeResize(kept);
  r.h1.conservativeResize(kept);
  r.coherence.conservativeResize(kept);
  return r;
}

}  // namespace quell
