// The classic data windows (F. J. Harris, "On the use of windows for harmonic analysis with the
// discrete Fourier transform", Proc. IEEE 66(1), 1978), in MATLAB's and SciPy's two variants:
// symmetric (MATLAB hamming(n), fir1, pwelch; scipy get_window(..., fftbins=False)) and periodic
// (the first n points of the symmetric window of n + 1; scipy.signal.welch's get_window default).
#pragma once

#include <Eigen/Core>
#include <string>

namespace quell {

// w(k), k = 0..n−1, with x = 2πk/D (D = n − 1 symmetric, D = n periodic):
//   hamming      0.54 − 0.46 cos x
//   hann         0.5 − 0.5 cos x          (zero at both ends when symmetric, as MATLAB hann)
//   rectangular  1
//   blackman     0.42 − 0.5 cos x + 0.08 cos 2x
enum class WindowType { hamming, hann, rectangular, blackman };

enum class WindowSymmetry {
  symmetric,  // MATLAB hamming(n) etc.: w(k) = w(n−1−k), exactly (the second half is mirrored)
  periodic,   // DFT-even: the symmetric window of n + 1 points without its last point
};

// The n-point window (n ≥ 1; a single point is [1] as in MATLAB). Throws InvalidArgument for
// n < 1.
Eigen::VectorXd window(WindowType type, Eigen::Index n,
                       WindowSymmetry symmetry = WindowSymmetry::symmetric);

// "hamming" | "hann" | "rect" | "blackman" (InvalidArgument naming the valid names otherwise).
WindowType parse_window_type(const std::string& name);

}  // namespace quell
