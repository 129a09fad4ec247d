// The tip-displacement sensor chain of thesis §5.1: amplifier (displacement sensitivity,
// clipping), the Fig. 5.2 level shifter as an affine map solved by nodal analysis, and an ADC
// that truncates as the Arduino's analogRead (counts = ⌊V·2^bits/V_ref⌋; the ATmega2560
// datasheet's "ADC conversion result", ADC = V_in·1024/V_ref), with seeded Gaussian noise
// (quell::gaussian_noise: bit-reproducible across standard libraries).
#include "quell/hardware/sensor_chain.hpp"

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/vibration/excitation.hpp"

namespace quell::hardware {
namespace {

void check_spec(const SensorChainSpec& s) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(positive(s.sensitivity_v_per_m),
          "sensor chain: sensitivity_v_per_m must be finite and > 0, found {}",
          s.sensitivity_v_per_m);
  require(positive(s.range_v), "sensor chain: range_v must be finite and > 0, found {}", s.range_v);
  require(std::isfinite(s.noise_v) && s.noise_v >= 0.0,
          "sensor chain: noise_v must be finite and >= 0, found {}", s.noise_v);
  require(s.adc_bits >= 1 && s.adc_bits <= 24, "sensor chain: adc bits must be 1..24, found {}",
          s.adc_bits);
  require(positive(s.adc_reference_v),
          "sensor chain: the ADC reference must be finite and > 0, found {} V", s.adc_reference_v);
  require(positive(s.sample_rate_hz),
          "sensor chain: the sample rate must be finite and > 0, found {} Hz", s.sample_rate_hz);
}

}  // namespace

SensorChain::SensorChain(SensorChainSpec spec) : spec_(std::move(spec)), map_{}, full_scale_(0.0) {
  check_spec(spec_);
  map_ = network_map(spec_.network);
  full_scale_ = std::ldexp(1.0, spec_.adc_bits);
  const double count = spec_.adc_reference_v / full_scale_;
  const double a = map_.gain * -spec_.range_v + map_.offset;
  const double b = map_.gain * spec_.range_v + map_.offset;
  require(std::min(a, b) >= -count && std::max(a, b) <= spec_.adc_reference_v + count,
          "sensor chain: the network maps the amplifier's ±{} V to {:.6g}…{:.6g} V, outside the "
          "ADC's 0…{} V",
          spec_.range_v, std::min(a, b), std::max(a, b), spec_.adc_reference_v);
}

SensorReading SensorChain::read(double displacement_m, double noise_v) const {
  require(std::isfinite(displacement_m) && std::isfinite(noise_v),
          "sensor chain: the displacement and noise must be finite, found {} m and {} V",
          displacement_m, noise_v);
  SensorReading r;
  const double v = spec_.sensitivity_v_per_m * displacement_m + noise_v;
  r.amplifier_v = std::clamp(v, -spec_.range_v, spec_.range_v);
  r.adc_v = map_.gain * r.amplifier_v + map_.offset;
  const double level = std::floor(r.adc_v / spec_.adc_reference_v * full_scale_);
  const double clamped = std::clamp(level, 0.0, full_scale_ - 1.0);
  r.counts = std::int64_t(clamped);
  r.clipped = r.amplifier_v != v || clamped != level;
  return r;
}

double SensorChain::displacement(std::int64_t counts) const {
  require(counts >= 0 && double(counts) < full_scale_,
          "sensor chain: counts must be 0..{}, found {}", std::int64_t(full_scale_) - 1, counts);
  const double adc_v = (double(counts) + 0.5) * spec_.adc_reference_v / full_scale_;
  return (adc_v - map_.offset) / map_.gain / spec_.sensitivity_v_per_m;
}

double SensorChain::quantization_step_m() const {
  return spec_.adc_reference_v / full_scale_ / std::abs(map_.gain) / spec_.sensitivity_v_per_m;
}

double SensorChain::lowest_displacement_m() const {
  return -map_.offset / map_.gain / spec_.sensitivity_v_per_m;
}

double SensorChain::highest_displacement_m() const {
  return (spec_.adc_reference_v - map_.offset) / map_.gain / spec_.sensitivity_v_per_m;
}

TimeSeries displacement_of_counts(const SensorChain& chain, const TimeSeries& record,
                                  const std::vector<std::string>& columns) {
  const double largest = std::ldexp(1.0, chain.spec().adc_bits) - 1.0;
  Matrix values = record.values();
  for (const std::string& name : columns) {
    const Eigen::Index j = record.channel(name);
    for (Eigen::Index k = 0; k < values.rows(); ++k) {
      const double c = record.values()(k, j);
      require(c >= 0.0 && c <= largest && c == std::floor(c),
              "column '{}', sample {}: expected ADC counts 0..{}, found {}", name, k + 1, largest,
              c);
      values(k, j) = chain.displacement(std::int64_t(c));
    }
  }
  return TimeSeries(record.t(), std::move(values), record.names());
}

SampledMeasurement measure(const SensorChain& chain, const TimeSeries& displacement_m,
                           std::uint64_t seed) {
  require(displacement_m.channels() == 1,
          "measure: expected a displacement series with 1 channel, found {}",
          displacement_m.channels());
  const Vector& t = displacement_m.t();
  const double dt = 1.0 / chain.spec().sample_rate_hz;
  const auto samples = Eigen::Index(std::floor((t[t.size() - 1] - t[0]) / dt)) + 1;
  const Vector grid = Vector::LinSpaced(samples, t[0], t[0] + double(samples - 1) * dt);
  const Vector x = resample(displacement_m, grid).values().col(0);
  const Vector noise =
      gaussian_noise(chain.spec().noise_v,
                     {.fs = chain.spec().sample_rate_hz, .duration = double(samples - 1) * dt},
                     seed)
          .values()
          .col(0);
  Matrix counts(samples, 1), estimate(samples, 1);
  for (Eigen::Index k = 0; k < samples; ++k) {
    const std::int64_t c = chain.read(x[k], noise[k]).counts;
    counts(k, 0) = double(c);
    estimate(k, 0) = chain.displacement(c);
  }
  return {TimeSeries(grid, counts, std::vector<std::string>{"counts"}),
          TimeSeries(grid, estimate, std::vector<std::string>{"displacement"})};
}

}  // namespace quell::hardware
