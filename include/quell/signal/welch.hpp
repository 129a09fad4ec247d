// Welch's averaged modified periodogram (P. D. Welch, IEEE Trans. Audio Electroacoust. 15(2),
// 1967), with MATLAB pwelch's defaults and scipy.signal.welch's definitions: power spectral
// density, cross spectral density, the H1 transfer-function estimate (MATLAB tfestimate) and the
// magnitude-squared coherence (mscohere).
#pragma once

#include <Eigen/Core>
#include <string>

namespace quell {

enum class WindowType { hamming, hann, rectangular, blackman };

struct WelchOptions {
  double fs = 1.0;  // sample rate in Hz (> 0)
  WindowType window = WindowType::hamming;
  Eigen::Index nperseg = 0;    // 0: MATLAB's default, the length giving 8 segments at noverlap
  Eigen::Index noverlap = -1;  // −1: half of nperseg (rounded down)
  Eigen::Index nfft = 0;  // 0: max(256, next power of 2 ≥ nperseg) as MATLAB; else ≥ nperseg
  bool onesided = true;   // one-sided (doubled except DC and Nyquist) or two-sided
  bool detrend_mean = false;  // subtract each segment's mean (SciPy's default 'constant');
                              // MATLAB pwelch does not
};

struct Spectrum {
  Eigen::VectorXd f;    // frequencies in Hz, ascending
  Eigen::MatrixXd psd;  // one column per signal column, units²/Hz
};

struct CrossSpectrum {
  Eigen::VectorXd f;
  Eigen::VectorXcd pxy;  // E[X* Y] density
};

struct TransferEstimate {
  Eigen::VectorXd f;
  Eigen::VectorXcd h;         // H1 = Pxy / Pxx (MATLAB tfestimate)
  Eigen::VectorXd coherence;  // |Pxy|² / (Pxx Pyy), in [0, 1]
};

// PSD of each column of x. Throws InvalidArgument naming the option for fs ≤ 0, nperseg longer
// than the signal or < 2, noverlap ≥ nperseg or < 0, nfft < nperseg, an empty or non-finite x.
Spectrum welch(const Eigen::Ref<const Eigen::MatrixXd>& x, const WelchOptions& options = {});

// Cross PSD of two equally long signals (scipy.signal.csd convention Pxy = conj(X)·Y).
CrossSpectrum csd(const Eigen::Ref<const Eigen::VectorXd>& x,
                  const Eigen::Ref<const Eigen::VectorXd>& y, const WelchOptions& options = {});

// The H1 estimate of the transfer function from x to y and the coherence.
TransferEstimate tfestimate(const Eigen::Ref<const Eigen::VectorXd>& x,
                            const Eigen::Ref<const Eigen::VectorXd>& y,
                            const WelchOptions& options = {});

// "hamming" | "hann" | "rect" | "blackman" (InvalidArgument naming the valid names otherwise).
WindowType parse_window_type(const std::string& name);

}  // namespace quell
