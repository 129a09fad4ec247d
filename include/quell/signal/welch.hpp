// Welch's averaged modified periodogram (P. D. Welch, IEEE Trans. Audio Electroacoust. 15(2),
// 1967), with MATLAB pwelch's defaults and scipy.signal.welch's definitions: power spectral
// density, cross spectral density, the H1 transfer-function estimate (MATLAB tfestimate) and the
// magnitude-squared coherence (mscohere).
//
// The signal is cut into K = ⌊(N − noverlap)/(nperseg − noverlap)⌋ segments x_s of nperseg
// samples (the tail that does not fill a segment is dropped, as both MATLAB and SciPy do); each is
// (optionally) mean- or line-removed, multiplied by the window w, zero-padded to nfft and
// transformed, X_s(k) = Σ_n w(n) x_s(n) e^{−2πikn/nfft}. Then
//   Pxy(f_k) = c_k / (fs Σ w²) · (1/K) Σ_s conj(X_s(k)) Y_s(k),   f_k = k fs / nfft,
// with c_k = 2 in the one-sided spectrum except at DC and (for even nfft) Nyquist, else 1. So
// ∫ Pxx df ≈ Σ Pxx(f_k) fs/nfft is the mean power of x (Parseval). scipy.signal.welch with the
// same window array, nperseg, noverlap, nfft, detrend (False, 'constant', 'linear'),
// return_onesided and scaling='density' gives the same numbers. The two-sided spectrum is returned
// on [0, fs) (MATLAB's 'twosided' range; SciPy's negative frequencies f − fs are the same bins).
//
// Cost: one FFTW real-to-complex plan (FFTW_ESTIMATE, so results are deterministic) reused for
// every segment, no allocation per segment; O(K nfft log nfft).
#pragma once

#include <Eigen/Core>
#include <string>

#include "quell/signal/window.hpp"

namespace quell {

struct WelchOptions {
  double fs = 1.0;  // sample rate in Hz (> 0)
  WindowType window = WindowType::hamming;
  // MATLAB pwelch: symmetric hamming(nperseg); scipy.signal.welch: periodic (get_window).
  WindowSymmetry symmetry = WindowSymmetry::symmetric;
  // 0: MATLAB's default, the length giving 8 segments: ⌊N/4.5⌋ with the default overlap, else
  // ⌊(N + 7·noverlap)/8⌋.
  Eigen::Index nperseg = 0;
  Eigen::Index noverlap = -1;  // −1: half of nperseg (rounded down)
  Eigen::Index nfft = 0;  // 0: max(256, next power of 2 ≥ nperseg) as MATLAB; else ≥ nperseg
  bool onesided = true;   // one-sided (doubled except DC and Nyquist) or two-sided
  bool detrend_mean = false;    // subtract each segment's mean (SciPy's default 'constant');
                                // MATLAB pwelch does not
  bool detrend_linear = false;  // subtract each segment's least-squares line (SciPy 'linear');
                                // includes the mean, so detrend_mean is then irrelevant
};

struct Spectrum {
  Eigen::VectorXd f;    // frequencies in Hz, ascending: nfft/2 + 1 (one-sided) or nfft points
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

// PSD of each column of x (N samples × channels). Throws InvalidArgument naming the option for
// fs ≤ 0, nperseg longer than the signal or < 2, noverlap ≥ nperseg or < 0 (but −1, the default),
// nfft < nperseg, an empty or non-finite x; NumericalError if the PSD overflows (samples near 1e154
// and beyond).
Spectrum welch(const Eigen::Ref<const Eigen::MatrixXd>& x, const WelchOptions& options = {});

// Cross PSD of two equally long signals (scipy.signal.csd convention Pxy = conj(X)·Y). Throws
// as welch, and InvalidArgument when the lengths differ.
CrossSpectrum csd(const Eigen::Ref<const Eigen::VectorXd>& x,
                  const Eigen::Ref<const Eigen::VectorXd>& y, const WelchOptions& options = {});

// The H1 estimate of the transfer function from x to y and the coherence. At a frequency where
// Pxx = 0 (no excitation; e.g. DC of mean-removed segments) h and the coherence are 0, not NaN.
TransferEstimate tfestimate(const Eigen::Ref<const Eigen::VectorXd>& x,
                            const Eigen::Ref<const Eigen::VectorXd>& y,
                            const WelchOptions& options = {});

}  // namespace quell
