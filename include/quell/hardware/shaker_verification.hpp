// The verification of the sensor chain of thesis §5.1 on synthetic shaker data: a shaker moves
// at 5 and 10 Hz; a laser (25 mm/V, recorded at 5 kHz by an oscilloscope) and the chain
// (accelerometer → amplifier → network → ADC at 148 Hz) both measure it; both records are
// filtered by a multiband FIR (fir1, passbands around the shaker frequencies, zero phase by
// filtfilt); the FFT peaks of both must sit at the shaker frequencies and their RMS values agree
// (the thesis measured 2.4498 vs 2.3787, "2.98 %" on real data).
//
//   const ShakerVerification v = verify_sensor_chain(chain, {});
//   v.accelerometer_peaks_hz  // ≈ {5, 10}
//   v.rms_difference_percent  // 100·|rms_acc − rms_laser| / rms_laser
#pragma once

#include <cstdint>
#include <vector>

#include "quell/hardware/sensor_chain.hpp"
#include "quell/lti/time_series.hpp"

namespace quell::hardware {

struct ShakerTest {
  std::vector<double> frequencies_hz = {5.0, 10.0};
  // 2.4 mm each: an RMS of 2.4 mm, as the thesis's records (2.38 and 2.45), within ±5 mm.
  std::vector<double> amplitudes_m = {2.4e-3, 2.4e-3};
  double duration_s = 10.0;      // the oscilloscope's 50 000 points at 5 kHz
  double laser_m_per_v = 0.025;  // 25 mm/V
  double laser_rate_hz = 5000.0;
  double laser_noise_v = 1e-3;          // σ at the laser output (assumed; not in the thesis)
  double passband_half_width_hz = 1.5;  // each FIR passband is f ± this
  double filter_length_s = 1.0;         // FIR order = this · sample rate (Hamming window)
  std::uint64_t seed = 1;               // chain noise: seed, laser noise: seed + 1
};

struct ShakerVerification {
  TimeSeries laser;                    // filtered laser displacement, m, at laser_rate_hz
  TimeSeries accelerometer;            // filtered chain displacement, m, at the chain's sample rate
  std::vector<double> laser_peaks_hz;  // the largest FFT peaks, one per shaker
  std::vector<double> accelerometer_peaks_hz;  // frequency, ascending
  double laser_rms_m = 0.0;
  double accelerometer_rms_m = 0.0;
  double rms_difference_percent = 0.0;  // 100·|rms_acc − rms_laser| / rms_laser
};

// Throws InvalidArgument when frequencies and amplitudes differ in length or are empty, a
// frequency is not inside (half-width, Nyquist of the chain − half-width), the bands overlap,
// or a value is not finite and positive.
ShakerVerification verify_sensor_chain(const SensorChain& chain, const ShakerTest& test = {});

}  // namespace quell::hardware
