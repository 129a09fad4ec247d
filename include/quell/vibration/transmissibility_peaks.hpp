// The peaks of a transmissibility curve with frequency, magnitude and dB, as thesis Table 2.3:
// located on the model's resonances for a harmonic curve (exact, independent of any grid), or
// picked as prominent local maxima of a sampled curve (an estimate from random excitation).
#pragma once

#include <string_view>
#include <vector>

#include "quell/lti/state_space.hpp"

namespace quell {

struct TransmissibilityPeak {
  double f_hz = 0.0;
  double magnitude = 0.0;  // |x_out / x_b|
  double db = 0.0;         // 20 log10(magnitude)
};

struct TransmissibilityPeakOptions {
  // A peak must rise this much above the higher of the two minima that separate it from its
  // neighbouring peaks (or the band ends): its topographic prominence, dB.
  double min_prominence_db = 3.0;
  std::size_t max_peaks = 0;  // keep the largest this many (0: all); reported by frequency
};

// Prominent local maxima of the sampled curve magnitude(f_hz) (f ascending, magnitude ≥ 0 and
// finite, equally long, ≥ 3 points), ascending in frequency; the end points are never peaks.
// Throws InvalidArgument naming the offending argument.
std::vector<TransmissibilityPeak> curve_peaks(const Vector& f_hz, const Vector& magnitude,
                                              const TransmissibilityPeakOptions& options = {});

// The peaks of harmonic_transmissibility(sys, base_input, output, ·) in [fmin, fmax] Hz, found
// without a user grid: for each pole pair λ (Im λ > 0) of the model with |λ|/2π in the band, T(ω)
// is maximized on [|λ| − 5|Re λ|, |λ| + 5|Re λ|] (clipped to the band) by zooming grids: 21
// points, then the 3-point neighbourhood of the best one, 12 times (the bracket shrinks 10× per
// pass, to ~1e-12 of its width; every pass is one freqresp call for all modes). A maximum on the
// bracket's edge is no peak (a mode the channel does not see). The prominence of each candidate is
// read from T on 64 logarithmically spaced points between neighbouring candidates (or the band
// ends). Throws as harmonic_transmissibility, and InvalidArgument unless 0 < fmin < fmax.
std::vector<TransmissibilityPeak> harmonic_peaks(const StateSpace& sys, std::string_view base_input,
                                                 std::string_view output, double fmin, double fmax,
                                                 const TransmissibilityPeakOptions& options = {});

}  // namespace quell
