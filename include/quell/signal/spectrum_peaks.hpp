// Peak picking on a sampled spectrum: local maxima above a threshold, their frequency refined by
// quadratic (parabolic) interpolation through the maximum and its two neighbours (J. O. Smith,
// "Spectral Audio Signal Processing", W3K 2011, section "Quadratic Interpolation of Spectral
// Peaks"). Works on whatever the caller passes: an amplitude spectrum, a PSD, or dB values
// (Smith recommends dB magnitudes for windowed sines).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace quell {

struct SpectrumPeak {
  double frequency = 0.0;  // interpolated: f(i) + p·Δf, p ∈ [−½, ½] the vertex offset in bins
  double value = 0.0;      // the parabola's value at its vertex (≥ y(i))
  Eigen::Index index = 0;  // the sample i of the local maximum
};

struct PeakOptions {
  double threshold = 0.0;      // only maxima with y(i) > threshold
  Eigen::Index max_peaks = 0;  // keep the largest max_peaks (0: all)
};

// Interior local maxima of y over the uniformly spaced, ascending frequencies f: y(i − 1) < y(i)
// > y(i + 1), or a flat top y(i − 1) < y(i) = … = y(j) > y(j + 1), reported once at i (its
// parabola puts a two-sample top half a bin to the right); the end points are never peaks,
// having one neighbour. Parabola through (−1, a), (0, b), (1, c): p = (a − c) / (2(a − 2b + c)),
// value = b − (a − c) p / 4. Sorted by value, largest first. Throws InvalidArgument when the
// sizes differ, for fewer than 3 samples, non-finite entries, or f not strictly increasing.
std::vector<SpectrumPeak> find_spectrum_peaks(const Eigen::Ref<const Eigen::VectorXd>& f,
                                              const Eigen::Ref<const Eigen::VectorXd>& y,
                                              const PeakOptions& options = {});

}  // namespace quell
