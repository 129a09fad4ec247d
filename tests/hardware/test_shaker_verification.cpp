// Tests of the §5.1 verification procedure on synthetic shaker data (5 and 10 Hz): the FFT
// peaks of both records at the shaker frequencies, the RMS of two sines of amplitude a
// (a·√(1/2 + 1/2) = a, closed form), the laser vs chain RMS difference (thesis: 2.98 % on real
// data) and a clipped chain that the procedure must catch.
#include <gtest/gtest.h>

#include <cmath>

#include "quell/base/error.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/hardware/shaker_verification.hpp"

namespace quell::hardware {
namespace {

const SensorChain& chain() {
  static const SensorChain c =
      read_sensor_chain(std::string(QUELL_SOURCE_DIR) + "/examples/sensors/bk4370_arduino.yaml");
  return c;
}

// Oracle: the shaker frequencies. The laser's 50 001 samples at 5 kHz put 5 and 10 Hz within
// 2e-5 bins of a bin (0.09998 Hz): its peaks to 1e-3 Hz. The chain's 1481 samples at 148 Hz
// give 0.09993 Hz bins with 5 Hz 0.03 bins off one, where parabolic refinement of a
// rectangular-window peak errs by up to a tenth of a bin: 0.01 Hz. The RMS of
// 2.4 sin(2π5t) + 2.4 sin(2π10t) mm is 2.4 mm (the FIR passes both to within 2 %); the chain's
// quantization (9.8 µm) and noise (2 µm) are far below 1 % of it.
TEST(ShakerVerification, BothSensorsSeeTheShakerFrequenciesAndAgreeInRms) {
  const ShakerVerification v = verify_sensor_chain(chain());
  ASSERT_EQ(v.laser_peaks_hz.size(), 2u);
  ASSERT_EQ(v.accelerometer_peaks_hz.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const double f = i == 0 ? 5.0 : 10.0;
    EXPECT_NEAR(v.laser_peaks_hz[i], f, 1e-3);
    EXPECT_NEAR(v.accelerometer_peaks_hz[i], f, 0.01);
  }
  EXPECT_NEAR(v.laser_rms_m, 2.4e-3, 0.02 * 2.4e-3);
  EXPECT_LT(v.rms_difference_percent, 1.0);
  EXPECT_EQ(v.accelerometer.samples(), 1481);
  EXPECT_EQ(v.laser.samples(), 50001);
}

// Oracle: amplitudes of 4 mm each reach ±8 mm, beyond the amplifier's ±5 V (±5 mm): the clipped
// chain loses a large part of the RMS, which the comparison must show (> 5 %).
TEST(ShakerVerification, ClippedChainFailsTheComparison) {
  const ShakerVerification v = verify_sensor_chain(chain(), {.amplitudes_m = {4e-3, 4e-3}});
  EXPECT_GT(v.rms_difference_percent, 5.0);
}

// Oracle: the contract (matching lists, bands inside the chain's Nyquist frequency, no overlap).
TEST(ShakerVerification, RejectsBadTests) {
  EXPECT_THROW((void)verify_sensor_chain(chain(), {.amplitudes_m = {1e-3}}), InvalidArgument);
  EXPECT_THROW((void)verify_sensor_chain(chain(), {.frequencies_hz = {5.0, 80.0}}),
               InvalidArgument);
  EXPECT_THROW((void)verify_sensor_chain(chain(), {.frequencies_hz = {5.0, 6.0}}), InvalidArgument);
}

}  // namespace
}  // namespace quell::hardware
