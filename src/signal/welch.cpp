// Welch's method (P. D. Welch, IEEE Trans. Audio Electroacoust. 15(2), 70–73, 1967): averaged
// modified periodograms of overlapping windowed segments, with MATLAB pwelch's defaults (8
// segments, 50 % overlap, symmetric Hamming, nfft = max(256, 2^⌈log2 nperseg⌉)) and the
// density scaling of scipy.signal.welch / csd. The formulas are in quell/signal/welch.hpp.
#include "quell/signal/welch.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "fft_plan.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using Eigen::Index;

struct Segmentation {
  Index nperseg = 0;
  Index noverlap = 0;
  Index nfft = 0;
  Index segments = 0;
  Index bins() const { return nfft / 2 + 1; }  // one-sided bins of a real signal
};

Index next_power_of_two(Index n) {
  Index p = 1;
  while (p < n) p *= 2;
  return p;
}

// MATLAB welchparse's rules for the defaults, then the checks of the contract.
Segmentation segmentation(Index samples, const WelchOptions& options) {
  require(std::isfinite(options.fs) && options.fs > 0.0, "welch: fs: expected > 0, got {}",
          options.fs);
  require(samples > 0, "welch: the signal is empty");
  require(options.noverlap >= -1, "welch: noverlap: expected ≥ 0 (or −1: half a segment), got {}",
          options.noverlap);
  require(options.nperseg >= 0, "welch: nperseg: expected ≥ 2 (or 0: MATLAB's default), got {}",
          options.nperseg);
  Segmentation s;
  s.nperseg = options.nperseg;
  s.noverlap = options.noverlap;
  if (s.nperseg == 0) s.nperseg = s.noverlap < 0 ? 2 * samples / 9 : (samples + 7 * s.noverlap) / 8;
  require(s.nperseg >= 2 && s.nperseg <= samples,
          "welch: nperseg: expected 2..{} (the signal has {} samples), got {}", samples, samples,
          s.nperseg);
  if (s.noverlap < 0) s.noverlap = s.nperseg / 2;
  require(s.noverlap < s.nperseg, "welch: noverlap: expected 0..{} (< nperseg = {}), got {}",
          s.nperseg - 1, s.nperseg, s.noverlap);
  s.nfft = options.nfft == 0 ? std::max<Index>(256, next_power_of_two(s.nperseg)) : options.nfft;
  require(s.nfft >= s.nperseg, "welch: nfft: expected ≥ nperseg = {}, got {}", s.nperseg, s.nfft);
  s.segments = (samples - s.noverlap) / (s.nperseg - s.noverlap);
  return s;
}

// Transforms the windowed (and optionally detrended) segments of a signal with one plan; the
// zero padding beyond nperseg is written once and never touched again. The linear trend of a
// segment is its least-squares line x̄ + slope·r(n), r(n) = n − (L − 1)/2 (r ⟂ 1, so the mean and
// the slope r·x / r·r decouple).
class SegmentTransform {
 public:
  SegmentTransform(const Segmentation& s, const Eigen::VectorXd& w, const WelchOptions& options)
      : plan_(s.nfft),
        window_(w),
        step_(s.nperseg - s.noverlap),
        detrend_mean_(options.detrend_mean || options.detrend_linear),
        detrend_linear_(options.detrend_linear),
        ramp_(
            Eigen::VectorXd::LinSpaced(s.nperseg, 0.0, static_cast<double>(s.nperseg - 1)).array() -
            0.5 * static_cast<double>(s.nperseg - 1)) {}

  // The transform of segment `index` of x (bins 0..nfft/2).
  Eigen::Map<const Eigen::VectorXcd> operator()(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                Index index) {
    const auto segment = x.segment(index * step_, window_.size());
    const double mean = detrend_mean_ ? segment.mean() : 0.0;
    const double slope = detrend_linear_ ? ramp_.dot(segment) / ramp_.squaredNorm() : 0.0;
    plan_.input().head(window_.size()) =
        (segment.array() - mean - slope * ramp_.array()) * window_.array();
    plan_.execute();
    return plan_.output();
  }

 private:
  detail::RealFftPlan plan_;
  const Eigen::VectorXd& window_;
  Index step_;
  bool detrend_mean_;
  bool detrend_linear_;
  Eigen::VectorXd ramp_;
};

// c_k / (fs Σw² K) for the one-sided bins (c_k = 2 but at DC and the Nyquist bin), 1/(fs Σw² K)
// for the two-sided spectrum.
Eigen::VectorXd density_scale(const Segmentation& s, const Eigen::VectorXd& w,
                              const WelchOptions& options) {
  const double scale = 1.0 / (options.fs * w.squaredNorm() * static_cast<double>(s.segments));
  Eigen::VectorXd c = Eigen::VectorXd::Constant(s.bins(), scale);
  if (options.onesided) {
    const Index last_doubled = s.nfft % 2 == 0 ? s.bins() - 2 : s.bins() - 1;
    c.segment(1, last_doubled).array() *= 2.0;
  }
  return c;
}

Eigen::VectorXd frequencies(const Segmentation& s, const WelchOptions& options) {
  const Index n = options.onesided ? s.bins() : s.nfft;
  return Eigen::VectorXd::LinSpaced(n, 0.0, static_cast<double>(n - 1)) *
         (options.fs / static_cast<double>(s.nfft));
}

// The two-sided spectrum of a real pair from its bins 0..nfft/2: P(nfft − k) = conj(P(k)).
template <class Vector>
Vector two_sided(const Vector& half, Index nfft) {
  const Index mirrored = nfft - half.size();
  Vector full(nfft);
  full << half, half.segment(1, mirrored).reverse().conjugate();
  return full;
}

// The PSD of one signal: Σ_s |X_s|² scaled (one transform, reused across the columns).
Eigen::VectorXd auto_spectrum(const Eigen::Ref<const Eigen::VectorXd>& x,
                              SegmentTransform& transform, const Segmentation& s,
                              const Eigen::VectorXd& scale, bool onesided) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(s.bins());
  for (Index k = 0; k < s.segments; ++k) sum += transform(x, k).cwiseAbs2();
  sum.array() *= scale.array();
  return onesided ? sum : two_sided(sum, s.nfft);
}

struct PairSpectra {
  Eigen::VectorXd pxx;
  Eigen::VectorXd pyy;
  Eigen::VectorXcd pxy;
};

// Pxx, Pyy and Pxy of a pair in one pass over the segments.
PairSpectra pair_spectra(const Eigen::Ref<const Eigen::VectorXd>& x,
                         const Eigen::Ref<const Eigen::VectorXd>& y, const Segmentation& s,
                         const Eigen::VectorXd& w, const WelchOptions& options) {
  SegmentTransform transform_x(s, w, options);
  SegmentTransform transform_y(s, w, options);
  PairSpectra p{Eigen::VectorXd::Zero(s.bins()), Eigen::VectorXd::Zero(s.bins()),
                Eigen::VectorXcd::Zero(s.bins())};
  for (Index k = 0; k < s.segments; ++k) {
    const auto X = transform_x(x, k);
    const auto Y = transform_y(y, k);
    p.pxx += X.cwiseAbs2();
    p.pyy += Y.cwiseAbs2();
    p.pxy += X.conjugate().cwiseProduct(Y);
  }
  const Eigen::VectorXd scale = density_scale(s, w, options);
  p.pxx.array() *= scale.array();
  p.pyy.array() *= scale.array();
  p.pxy.array() *= scale.array();
  require<NumericalError>(p.pxx.allFinite() && p.pyy.allFinite() && p.pxy.allFinite(),
                          "welch: the spectra overflowed (samples near the largest double)");
  if (!options.onesided)
    p = {two_sided(p.pxx, s.nfft), two_sided(p.pyy, s.nfft), two_sided(p.pxy, s.nfft)};
  return p;
}

Segmentation checked_pair(const Eigen::Ref<const Eigen::VectorXd>& x,
                          const Eigen::Ref<const Eigen::VectorXd>& y, const WelchOptions& options,
                          const char* name) {
  require(x.size() == y.size(), "{}: x has {} samples, y has {}", name, x.size(), y.size());
  require(x.allFinite() && y.allFinite(), "{}: the signals hold a non-finite sample", name);
  return segmentation(x.size(), options);
}

}  // namespace

Spectrum welch(const Eigen::Ref<const Eigen::MatrixXd>& x, const WelchOptions& options) {
  require(x.cols() > 0, "welch: the signal has no columns");
  const Segmentation s = segmentation(x.rows(), options);
  require(x.allFinite(), "welch: the signal holds a non-finite sample");
  const Eigen::VectorXd w = window(options.window, s.nperseg, options.symmetry);
  const Eigen::VectorXd scale = density_scale(s, w, options);
  SegmentTransform transform(s, w, options);
  Spectrum result{frequencies(s, options), Eigen::MatrixXd(0, x.cols())};
  result.psd.resize(result.f.size(), x.cols());
  for (Index j = 0; j < x.cols(); ++j)
    result.psd.col(j) = auto_spectrum(x.col(j), transform, s, scale, options.onesided);
  require<NumericalError>(result.psd.allFinite(),
                          "welch: the PSD overflowed (samples near the largest double)");
  return result;
}

CrossSpectrum csd(const Eigen::Ref<const Eigen::VectorXd>& x,
                  const Eigen::Ref<const Eigen::VectorXd>& y, const WelchOptions& options) {
  const Segmentation s = checked_pair(x, y, options, "csd");
  const Eigen::VectorXd w = window(options.window, s.nperseg, options.symmetry);
  return {frequencies(s, options), pair_spectra(x, y, s, w, options).pxy};
}

TransferEstimate tfestimate(const Eigen::Ref<const Eigen::VectorXd>& x,
                            const Eigen::Ref<const Eigen::VectorXd>& y,
                            const WelchOptions& options) {
  const Segmentation s = checked_pair(x, y, options, "tfestimate");
  const Eigen::VectorXd w = window(options.window, s.nperseg, options.symmetry);
  const auto [pxx, pyy, pxy] = pair_spectra(x, y, s, w, options);
  TransferEstimate result{frequencies(s, options), Eigen::VectorXcd::Zero(pxx.size()),
                          Eigen::VectorXd::Zero(pxx.size())};
  for (Index k = 0; k < pxx.size(); ++k) {
    if (pxx(k) == 0.0) continue;  // no excitation at this frequency: 0 rather than NaN
    result.h(k) = pxy(k) / pxx(k);
    // ≤ 1 by Cauchy–Schwarz; the clamp removes the rounding above 1.
    if (pyy(k) > 0.0) result.coherence(k) = std::min(1.0, std::norm(pxy(k)) / (pxx(k) * pyy(k)));
  }
  return result;
}

}  // namespace quell
