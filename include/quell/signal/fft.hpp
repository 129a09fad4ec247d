// The discrete Fourier transform through FFTW (Frigo & Johnson, Proc. IEEE 93(2), 2005), with
// MATLAB's conventions: X(k) = Σ_{n=0}^{N−1} x(n) e^{−2πikn/N}, k = 0..N−1, unnormalized; the
// inverse carries 1/N. Plans are made with FFTW_ESTIMATE, so every run gives the same bits.
#pragma once

#include <Eigen/Core>

namespace quell {

// MATLAB fft(x, n): the n-point DFT of a real signal, zero-padded or truncated to n samples
// (n = 0: n = x.size()). All n bins (the upper half is the conjugate mirror). Throws
// InvalidArgument for an empty or non-finite x or n < 0.
Eigen::VectorXcd fft(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Index n = 0);

// The DFT of a complex signal (MATLAB fft of a complex vector). Throws as fft.
Eigen::VectorXcd fft_complex(const Eigen::Ref<const Eigen::VectorXcd>& x);

// The inverse DFT, x(n) = (1/N) Σ X(k) e^{+2πikn/N} (MATLAB ifft). Throws as fft.
Eigen::VectorXcd ifft(const Eigen::Ref<const Eigen::VectorXcd>& X);

// MATLAB ifft(X, n, 'symmetric') from the half spectrum: the real n-point signal whose DFT has
// the bins X(0..⌊n/2⌋) (X.size() must be ⌊n/2⌋ + 1) and their conjugate mirror, with the 1/n of
// ifft. Throws InvalidArgument for n < 1, a wrong X.size() or non-finite bins.
Eigen::VectorXd ifft_symmetric(const Eigen::Ref<const Eigen::VectorXcd>& half, Eigen::Index n);

// The one-sided amplitude spectrum of each column of x sampled at fs: f(k) = k fs/N for
// k = 0..⌊N/2⌋ and amplitude(k) = |X(k)|/N at DC and (for even N) Nyquist, 2|X(k)|/N elsewhere,
// so a sine A sin(2π f t + φ) with f on a bin gives amplitude A there (rectangular window).
struct AmplitudeSpectrum {
  Eigen::VectorXd f;          // Hz, ascending
  Eigen::MatrixXd amplitude;  // one column per signal column, in the signal's unit
};

// Throws InvalidArgument for fs ≤ 0 or an empty or non-finite x.
AmplitudeSpectrum amplitude_spectrum(const Eigen::Ref<const Eigen::MatrixXd>& x, double fs);

}  // namespace quell
