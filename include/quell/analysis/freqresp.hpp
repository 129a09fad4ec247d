// Frequency response G(jω) (or G(e^{jωTs})) on a grid of frequencies, and Bode / singular-value
// data derived from it. A modal (block-diagonal) A costs O(n·p·m) per frequency (residue form,
// quell::ModalFrequencyResponse); any other A is reduced to Hessenberg form once, so each
// frequency costs O(n²·(m + p)).
#pragma once

#include <vector>

#include "quell/lti/state_space.hpp"

namespace quell {

struct FrequencyResponse {
  Vector w;                             // rad/s
  std::vector<ComplexMatrix> response;  // one p×m matrix per frequency
};

// G at each ω in w (rad/s, finite, ≥ 0), D included: s = jω (continuous) or z = e^{jωTs}
// (discrete). Static gains (nx = 0) give D. Throws InvalidArgument naming the first frequency
// that is not finite or negative, NumericalError naming a frequency where sI − A is singular to
// working precision (a pole).
FrequencyResponse freqresp(const StateSpace& sys, const Vector& w);

// n points logarithmically spaced from wmin to wmax (rad/s), end points exact. Needs
// 0 < wmin ≤ wmax finite and points ≥ 1 (InvalidArgument otherwise).
Vector logspace_frequencies(double wmin, double wmax, Eigen::Index points);

// A default grid as MATLAB's: from two decades below the slowest to two decades above the fastest
// nonzero pole (natural frequency |λ|, or |log λ|/Ts discrete), rounded out to whole decades;
// around 1 rad/s when there is no nonzero pole. Discrete: clipped at the Nyquist frequency π/Ts
// (and starting at least three decades below it).
Vector default_frequencies(const StateSpace& sys, Eigen::Index points = 500);

struct BodeResponse {
  Vector w;             // rad/s
  Matrix magnitude_db;  // frequencies × (p·m); column i + p·j is output i, input j; −inf where
                        // G_ij = 0
  Matrix phase_deg;     // same layout, unwrapped along frequency: starts at the principal value
                        // in (−180°, 180°], then consecutive values differ by at most 180°
};

BodeResponse bode(const StateSpace& sys, const Vector& w);

struct SigmaResponse {
  Vector w;   // rad/s
  Matrix sv;  // frequencies × min(p, m), singular values (absolute, not dB), descending
};

SigmaResponse sigma(const StateSpace& sys, const Vector& w);

}  // namespace quell
