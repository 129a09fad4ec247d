// The tip-displacement sensor chain of thesis §5.1: accelerometer and charge amplifier set to a
// displacement sensitivity (1 mm ↔ 1000 mV, clipping at ±5 V), the level-shifting resistor
// network of Fig. 5.2, and an ADC (Arduino Mega: 10 bits at a 5 V reference, ~148 Hz through
// the serial port), with seeded white noise at the amplifier output. Forward: displacement →
// volts → counts; inverse: counts → displacement.
//
//   const SensorChain chain = read_sensor_chain("examples/sensors/bk4370_arduino.yaml");
//   const SensorReading r = chain.read(0.002);    // 2 mm → r.counts
//   chain.displacement(r.counts)                  // within one quantization step of 2 mm
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quell/hardware/resistor_network.hpp"
#include "quell/lti/time_series.hpp"

namespace quell::hardware {

struct SensorChainSpec {
  std::string name;
  double sensitivity_v_per_m = 0.0;  // amplifier output per displacement, > 0 (1 V/mm = 1000)
  double range_v = 0.0;              // the amplifier clips at ±range_v, > 0
  double noise_v = 0.0;              // σ of white noise at the amplifier output, ≥ 0
  ResistorNetwork network;
  int adc_bits = 10;              // 1..24
  double adc_reference_v = 5.0;   // > 0
  double sample_rate_hz = 148.0;  // > 0
};

struct SensorReading {
  double amplifier_v = 0.0;  // after clipping
  double adc_v = 0.0;        // network output
  std::int64_t counts = 0;   // ⌊adc_v · 2^bits / reference⌋ clamped to 0..2^bits − 1
  bool clipped = false;      // amplifier clipped or ADC out of range
};

// The chain with its network solved once (network_map), so each reading costs a few flops.
class SensorChain {
 public:
  // Throws InvalidArgument for a value outside the ranges above, as network_map, or when the
  // network maps the amplifier's range outside 0…reference by more than one count (the ADC
  // could not see the whole range).
  explicit SensorChain(SensorChainSpec spec);

  // One reading of a displacement (m) with `noise_v` (V) added at the amplifier output.
  SensorReading read(double displacement_m, double noise_v = 0.0) const;
  // The displacement (m) at the middle of a count's voltage bin: the inverse of read within
  // half a quantization step, for displacements inside the range. Throws InvalidArgument for a
  // count outside 0..2^bits − 1.
  double displacement(std::int64_t counts) const;
  // One count in metres of displacement: reference / 2^bits / (gain · sensitivity).
  double quantization_step_m() const;
  // The displacements that map to 0 V and to the reference at the ADC (m).
  double lowest_displacement_m() const;
  double highest_displacement_m() const;

  const SensorChainSpec& spec() const { return spec_; }
  const NetworkMap& network() const { return map_; }

 private:
  SensorChainSpec spec_;
  NetworkMap map_;
  double full_scale_ = 0.0;  // 2^bits
};

struct SampledMeasurement {
  TimeSeries counts;        // ADC counts at the chain's sample rate
  TimeSeries displacement;  // counts → displacement (m)
};

// The chain sampling a displacement history (m, one channel) at its sample rate from the
// series' first time through its last, linearly interpolated between the given samples, with
// the noise quell::gaussian_noise(noise_v, ..., seed) at the amplifier output (the same samples
// on every platform). Throws InvalidArgument unless the series has one channel.
SampledMeasurement measure(const SensorChain& chain, const TimeSeries& displacement_m,
                           std::uint64_t seed);

// The chain's inverse over a record: the columns `columns` of `record` (ADC counts, each a whole
// number 0..2^bits − 1) back to the displacement (m) at the middle of each count's voltage bin
// (SensorChain::displacement: the amplifier's gain and offset and the network undone), the other
// columns as they are. The chain has no dynamics (the amplifier's sensitivity is flat over its
// band, the network is resistive), so the inverse holds at every frequency the record resolves,
// up to its Nyquist frequency; what the chain loses (half a quantization step, the noise,
// clipping) it cannot give back. Throws InvalidArgument naming the column and the 1-based sample
// of a count that is not a whole number in range ("column 'tip', sample 17: expected ADC counts
// 0..1023, found 1024.5"), and as TimeSeries::channel for a column the record lacks.
TimeSeries displacement_of_counts(const SensorChain& chain, const TimeSeries& record,
                                  const std::vector<std::string>& columns);

}  // namespace quell::hardware
