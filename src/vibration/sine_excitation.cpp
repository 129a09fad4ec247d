// Harmonic excitations: a sine, a stepped sine with continuous phase, and the linear and
// logarithmic chirps of scipy.signal.chirp (phase θ(t) = 2π ∫₀ᵗ f(τ) dτ, with sin for cos).
#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/base/numbers.hpp"
#include "quell/vibration/excitation.hpp"

namespace quell {

namespace {

void require_frequency(double f, const char* what) {
  require(std::isfinite(f) && f >= 0.0, "excitation: {} must be finite and ≥ 0 Hz, got {}", what,
          f);
}

void require_amplitude(double amplitude) {
  require(std::isfinite(amplitude), "excitation: amplitude must be finite, got {}", amplitude);
}

// amplitude·sin(θ(t_k)) as a one-channel series.
template <class Phase>
TimeSeries harmonic(double amplitude, Vector t, const std::string& name, Phase theta) {
  Matrix x(t.size(), 1);
  for (Eigen::Index k = 0; k < t.size(); ++k) x(k, 0) = amplitude * std::sin(theta(t(k)));
  return TimeSeries(std::move(t), std::move(x), std::vector<std::string>{name});
}

}  // namespace

TimeSeries sine(double amplitude, double frequency, const SampleGrid& grid, double phase) {
  require_amplitude(amplitude);
  require_frequency(frequency, "frequency");
  require(std::isfinite(phase), "excitation: phase must be finite, got {}", phase);
  return harmonic(amplitude, sample_times(grid), grid.name,
                  [&](double t) { return two_pi * frequency * t + phase; });
}

TimeSeries stepped_sine(double amplitude, const std::vector<double>& frequencies, double dwell,
                        const SampleGrid& grid) {
  require_amplitude(amplitude);
  require(!frequencies.empty(), "stepped sine: the list of frequencies is empty");
  for (const double f : frequencies) require_frequency(f, "every stepped-sine frequency");
  require(std::isfinite(dwell) && dwell > 0.0, "stepped sine: dwell must be > 0 s, got {}", dwell);
  SampleGrid full = grid;
  full.duration = dwell * static_cast<double>(frequencies.size());
  // θ at the start of step i: 2π dwell Σ_{j<i} f_j; the last sample (t = duration) stays on the
  // last step.
  std::vector<double> start_phase(frequencies.size(), 0.0);
  for (std::size_t i = 1; i < frequencies.size(); ++i)
    start_phase[i] = start_phase[i - 1] + two_pi * frequencies[i - 1] * dwell;
  return harmonic(amplitude, sample_times(full), grid.name, [&](double t) {
    const auto step = std::min(static_cast<std::size_t>(t / dwell), frequencies.size() - 1);
    return start_phase[step] + two_pi * frequencies[step] * (t - dwell * static_cast<double>(step));
  });
}

TimeSeries swept_sine(double amplitude, double f0, double f1, SweepLaw law,
                      const SampleGrid& grid) {
  require_amplitude(amplitude);
  require_frequency(f0, "f0");
  require_frequency(f1, "f1");
  const double T = grid.duration;
  require(T > 0.0, "swept sine: duration must be > 0 s, got {}", T);
  if (law == SweepLaw::linear)
    return harmonic(amplitude, sample_times(grid), grid.name,
                    [&](double t) { return two_pi * (f0 * t + (f1 - f0) * t * t / (2.0 * T)); });
  require(f0 > 0.0 && f1 > 0.0 && f0 != f1,
          "swept sine: a logarithmic sweep needs f0, f1 > 0 and f0 ≠ f1, got f0 = {}, f1 = {}", f0,
          f1);
  const double log_ratio = std::log(f1 / f0);
  return harmonic(amplitude, sample_times(grid), grid.name, [&](double t) {
    return two_pi * f0 * T * std::expm1(log_ratio * t / T) / log_ratio;
  });
}

SweepLaw parse_sweep_law(const std::string& name) {
  if (name == "linear") return SweepLaw::linear;
  if (name == "log" || name == "logarithmic") return SweepLaw::logarithmic;
  throw InvalidArgument(
      fmt::format("swept sine: unknown law '{}' (valid: linear, log, logarithmic)", name));
}

}  // namespace quell
