// The sensor-chain verification of thesis §5.1 on synthetic shaker data: laser at 5 kHz vs the
// chain at its sample rate, multiband FIR (MATLAB fir1 'DC-0', Hamming) applied forward and
// backward (filtfilt), FFT amplitude-spectrum peaks (parabolic refinement) and the relative
// difference of the two RMS values.
#include "quell/hardware/shaker_verification.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/signal/fft.hpp"
#include "quell/signal/filter.hpp"
#include "quell/signal/fir1.hpp"
#include "quell/signal/rms.hpp"
#include "quell/signal/spectrum_peaks.hpp"
#include "quell/vibration/excitation.hpp"

namespace quell::hardware {
namespace {

void check_test(const ShakerTest& t, double chain_rate) {
  require(!t.frequencies_hz.empty() && t.frequencies_hz.size() == t.amplitudes_m.size(),
          "shaker test: expected as many amplitudes as frequencies (≥ 1), found {} and {}",
          t.amplitudes_m.size(), t.frequencies_hz.size());
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  for (const double v : {t.duration_s, t.laser_m_per_v, t.laser_rate_hz, t.passband_half_width_hz,
                         t.filter_length_s})
    require(positive(v),
            "shaker test: durations, rates and widths must be finite and > 0, "
            "found {}",
            v);
  require(std::isfinite(t.laser_noise_v) && t.laser_noise_v >= 0.0,
          "shaker test: laser_noise_v must be finite and >= 0, found {}", t.laser_noise_v);
  const double w = t.passband_half_width_hz;
  for (std::size_t i = 0; i < t.frequencies_hz.size(); ++i) {
    const double f = t.frequencies_hz[i];
    require(positive(t.amplitudes_m[i]), "shaker test: amplitude {} must be > 0, found {}", i,
            t.amplitudes_m[i]);
    require(f > w && f + w < chain_rate / 2,
            "shaker test: frequency {} Hz must lie in ({}, {}) Hz (band ± {} Hz inside the "
            "chain's Nyquist frequency)",
            f, w, chain_rate / 2 - w, w);
    // The message's arguments are evaluated even when the condition holds: no [i − 1] at i = 0
    // (found by libstdc++'s assertions in `make sanitize`).
    if (i > 0)
      require(f - w > t.frequencies_hz[i - 1] + w,
              "shaker test: frequencies must ascend with non-overlapping ±{} Hz bands, found {} "
              "after {}",
              w, f, t.frequencies_hz[i - 1]);
  }
}

// The shaker displacement Σ a_i sin(2π f_i t) on the grid t_k = k/fs over the test's duration.
TimeSeries shaker_motion(const ShakerTest& t, double fs) {
  const SampleGrid grid{.fs = fs, .duration = t.duration_s, .name = "x"};
  Vector x = Vector::Zero(sample_times(grid).size());
  for (std::size_t i = 0; i < t.frequencies_hz.size(); ++i)
    x += sine(t.amplitudes_m[i], t.frequencies_hz[i], grid).values().col(0);
  return TimeSeries(sample_times(grid), x, "x");
}

// fir1 'DC-0' with passbands f ± w at sample rate fs, applied forward and backward.
Vector multiband(const Vector& x, const ShakerTest& t, double fs) {
  Vector edges(Eigen::Index(2 * t.frequencies_hz.size()));
  for (std::size_t i = 0; i < t.frequencies_hz.size(); ++i) {
    edges[Eigen::Index(2 * i)] = (t.frequencies_hz[i] - t.passband_half_width_hz) / (fs / 2);
    edges[Eigen::Index(2 * i + 1)] = (t.frequencies_hz[i] + t.passband_half_width_hz) / (fs / 2);
  }
  const auto order = Eigen::Index(std::round(t.filter_length_s * fs));
  const Vector b = fir1(order, edges, FirType::dc0);
  return filtfilt(b, Vector::Ones(1), x).col(0);
}

// The frequencies of the `count` largest amplitude-spectrum peaks, ascending.
std::vector<double> peaks(const Vector& x, double fs, std::size_t count) {
  const AmplitudeSpectrum s = amplitude_spectrum(x, fs);
  std::vector<double> f;
  for (const SpectrumPeak& p :
       find_spectrum_peaks(s.f, s.amplitude.col(0), {.max_peaks = Eigen::Index(count)}))
    f.push_back(p.frequency);
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

ShakerVerification verify_sensor_chain(const SensorChain& chain, const ShakerTest& test) {
  const double chain_rate = chain.spec().sample_rate_hz;
  check_test(test, chain_rate);
  const TimeSeries motion = shaker_motion(test, test.laser_rate_hz);
  const Vector laser_noise =
      gaussian_noise(test.laser_noise_v, {.fs = test.laser_rate_hz, .duration = test.duration_s},
                     test.seed + 1)
          .values()
          .col(0);
  const Vector laser_raw = motion.values().col(0) + test.laser_m_per_v * laser_noise;
  const SampledMeasurement measured = measure(chain, motion, test.seed);
  const Vector laser = multiband(laser_raw, test, test.laser_rate_hz);
  const Vector accelerometer = multiband(measured.displacement.values().col(0), test, chain_rate);
  ShakerVerification v{
      .laser = TimeSeries(motion.t(), laser, "laser"),
      .accelerometer = TimeSeries(measured.displacement.t(), accelerometer, "accelerometer")};
  const std::size_t n = test.frequencies_hz.size();
  v.laser_peaks_hz = peaks(laser, test.laser_rate_hz, n);
  v.accelerometer_peaks_hz = peaks(accelerometer, chain_rate, n);
  v.laser_rms_m = rms(laser);
  v.accelerometer_rms_m = rms(accelerometer);
  v.rms_difference_percent =
      100.0 * std::abs(v.accelerometer_rms_m - v.laser_rms_m) / v.laser_rms_m;
  return v;
}

}  // namespace quell::hardware
