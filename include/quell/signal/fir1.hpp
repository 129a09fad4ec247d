// Window-method FIR filter design as MATLAB's fir1 (and, as an option, Octave signal's fir1,
// which samples the ideal response on a grid instead: see FirMethod).
//
// The ideal piecewise-constant response has band edges 0 < w₁ < … < w_m < 1 (normalized to the
// Nyquist frequency, MATLAB's Wn) and bands of gain 1 (pass) or 0 (stop), alternating; `type`
// says whether the first band passes. The order-n filter b(0..n) is the ideal impulse response
// delayed by n/2, truncated and multiplied by the symmetric window of n + 1 points; then scaled
// (by default) so that |H| = 1 at the centre of the first passband: at DC if the first band
// passes, at Nyquist if the first passband is the last band (highpass), else at (w₁ + w₂)/2.
//
// A filter whose last band passes (highpass, bandstop, dc-1 with an even number of edges, dc-0
// with an odd number) must have an even order (an odd order puts a zero at Nyquist): as MATLAB
// and Octave, an odd order is incremented by one and the result has n + 2 coefficients.
#pragma once

#include <Eigen/Core>
#include <string>

#include "quell/signal/window.hpp"

namespace quell {

enum class FirType {
  lowpass,   // 'low': one edge, first band passes
  highpass,  // 'high': one edge, first band stops
  bandpass,  // 'bandpass': two edges, first band stops
  bandstop,  // 'stop': two edges, first band passes
  dc0,       // 'DC-0': any number of edges, first band stops (multiband)
  dc1,       // 'DC-1': any number of edges, first band passes (multiband)
};

enum class FirMethod {
  // MATLAB fir1 (and scipy.signal.firwin): the exact ideal impulse response,
  // h(k) = Σ_bands gain·[w_hi sinc(w_hi (k − n/2)) − w_lo sinc(w_lo (k − n/2))].
  window,
  // Octave signal's fir1 (= fir2(n, f, m, grid, 2, window)): the ideal response sampled on a grid
  // of max(512, n + 1) points rounded up to a power of 2, the edges ramped over 2 grid steps,
  // inverse FFT, truncated and windowed. Differs from MATLAB's by O(1e-3).
  octave_frequency_sampling,
};

struct Fir1Options {
  WindowType window = WindowType::hamming;  // symmetric, n + 1 points (MATLAB hamming(n+1))
  bool scale = true;                        // MATLAB 'scale' (default) / 'noscale'
  FirMethod method = FirMethod::window;
};

// The n + 1 (or n + 2, see above) coefficients b of the FIR filter H(z) = Σ b(k) z^−k.
// Throws InvalidArgument naming the input for order < 1, cutoffs outside (0, 1) or not strictly
// increasing, a number of cutoffs that does not fit the type (low/high: 1, bandpass/stop: 2,
// dc-0/dc-1: ≥ 1).
Eigen::VectorXd fir1(Eigen::Index order, const Eigen::VectorXd& cutoff, FirType type,
                     const Fir1Options& options = {});

// "low" | "high" | "bandpass" | "stop" | "dc-0" | "dc-1" (InvalidArgument otherwise).
FirType parse_fir_type(const std::string& name);

}  // namespace quell
