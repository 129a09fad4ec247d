// FIR design by the window method, as MATLAB's fir1 (Oppenheim & Schafer, "Discrete-Time Signal
// Processing", 3rd ed., section 7.5: the ideal impulse response truncated by a window), with
// fir1's band conventions, order increment and passband scaling; Octave's frequency-sampling
// variant is in fir_frequency_sampling.cpp.
#include "quell/signal/fir1.hpp"

#include <cmath>
#include <numbers>

#include "fir_bands.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using Eigen::Index;

bool first_band_passes(FirType type) {
  return type == FirType::lowpass || type == FirType::bandstop || type == FirType::dc1;
}

void check_cutoffs(const Eigen::VectorXd& cutoff, FirType type) {
  const Index m = cutoff.size();
  const bool one = type == FirType::lowpass || type == FirType::highpass;
  const bool two = type == FirType::bandpass || type == FirType::bandstop;
  require(m >= 1 && (!one || m == 1) && (!two || m == 2),
          "fir1: cutoff: expected {} frequencies for this filter type, got {}",
          one ? "1" : (two ? "2" : "≥ 1"), m);
  for (Index j = 0; j < m; ++j) {
    require(std::isfinite(cutoff(j)) && cutoff(j) > 0.0 && cutoff(j) < 1.0,
            "fir1: cutoff {}: expected in (0, 1) (normalized to the Nyquist frequency), got {}",
            j + 1, cutoff(j));
    if (j > 0)  // (the message's arguments are evaluated before require tests: no cutoff(−1))
      require(cutoff(j) > cutoff(j - 1),
              "fir1: cutoff: expected strictly increasing, got {} after {}", cutoff(j),
              cutoff(j - 1));
  }
}

detail::FirBands bands(const Eigen::VectorXd& cutoff, FirType type) {
  const Index m = cutoff.size();
  detail::FirBands b{Eigen::VectorXd(m + 2), Eigen::VectorXd(m + 1)};
  b.edges << 0.0, cutoff, 1.0;
  const int first = first_band_passes(type) ? 1 : 0;
  for (Index j = 0; j <= m; ++j) b.gains(j) = static_cast<double>((first + j) % 2);
  return b;
}

double sinc(double x) {
  if (x == 0.0) return 1.0;
  const double px = std::numbers::pi * x;
  return std::sin(px) / px;
}

// h(k) = Σ_j g_j [e_{j+1} sinc(e_{j+1} t) − e_j sinc(e_j t)], t = k − n/2: the ideal response.
Eigen::VectorXd ideal_impulse_response(Index order, const detail::FirBands& b) {
  Eigen::VectorXd h = Eigen::VectorXd::Zero(order + 1);
  for (Index k = 0; k <= order; ++k) {
    const double t = static_cast<double>(k) - 0.5 * static_cast<double>(order);
    for (Index j = 0; j < b.gains.size(); ++j) {
      if (b.gains(j) == 0.0) continue;
      const double lo = b.edges(j), hi = b.edges(j + 1);
      h(k) += hi * sinc(hi * t) - lo * sinc(lo * t);
    }
  }
  return h;
}

// The frequency (normalized) where fir1 makes |H| = 1: DC, Nyquist, or the first passband's
// centre.
double scaling_frequency(const detail::FirBands& b) {
  if (b.gains(0) == 1.0) return 0.0;
  if (b.edges(2) == 1.0) return 1.0;  // the first passband is [w₁, 1]: highpass
  return 0.5 * (b.edges(1) + b.edges(2));
}

Eigen::VectorXd scaled(const Eigen::VectorXd& h, double w0) {
  // |H(e^{iπw₀})| of a linear-phase filter: |Σ h(k) cos(π w₀ (k − n/2))|.
  const double centre = 0.5 * static_cast<double>(h.size() - 1);
  double gain = 0.0;
  for (Index k = 0; k < h.size(); ++k)
    gain += h(k) * std::cos(std::numbers::pi * w0 * (static_cast<double>(k) - centre));
  require<NumericalError>(std::abs(gain) > 0.0,
                          "fir1: the designed filter has zero gain at the scaling frequency {}",
                          w0);
  return h / std::abs(gain);
}

}  // namespace

Eigen::VectorXd fir1(Index order, const Eigen::VectorXd& cutoff, FirType type,
                     const Fir1Options& options) {
  require(order >= 1, "fir1: order: expected ≥ 1, got {}", order);
  check_cutoffs(cutoff, type);
  const detail::FirBands b = bands(cutoff, type);
  // A passband at Nyquist needs a type-I (even-order) filter: MATLAB and Octave increment.
  if (b.gains(b.gains.size() - 1) == 1.0 && order % 2 == 1) ++order;
  const Eigen::VectorXd w = window(options.window, order + 1);
  const Eigen::VectorXd h = options.method == FirMethod::window
                                ? Eigen::VectorXd(ideal_impulse_response(order, b).cwiseProduct(w))
                                : detail::octave_frequency_sampling(order, b, w);
  return options.scale ? scaled(h, scaling_frequency(b)) : h;
}

FirType parse_fir_type(const std::string& name) {
  if (name == "low") return FirType::lowpass;
  if (name == "high") return FirType::highpass;
  if (name == "bandpass") return FirType::bandpass;
  if (name == "stop") return FirType::bandstop;
  if (name == "dc-0") return FirType::dc0;
  if (name == "dc-1") return FirType::dc1;
  throw InvalidArgument(
      fmt::format("fir type: expected low, high, bandpass, stop, dc-0 or dc-1, got '{}'", name));
}

}  // namespace quell
