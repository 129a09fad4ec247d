// The target processors of processor-in-the-loop and their cost model (pil_target.hpp). The
// figures and where they come from:
// - ATmega2560: 16 MHz, 256 KiB flash, 8 KiB SRAM (Atmel 2549Q §1); analogRead at the Arduino
//   core's ADC prescaler 128 (125 kHz ADC clock) takes 13 ADC clocks = 104 µs (§26.4, a normal
//   conversion; the first one after enabling takes 25).
// - Teensy 4.1: 600 MHz, 8 MiB flash, 1 MiB RAM (PJRC); analogRead of the Teensyduino core with
//   its default 10-bit setting and averaging of 4 takes about 5 µs (assumed, not measured here).
// - margin 25% on both: an assumption for the interrupt entry and exit, the loop-delay ring buffer
//   and AccelStepper::run between samples, not a measurement.
#include "quell/codegen/pil_target.hpp"

#include "quell/base/error.hpp"

namespace quell::codegen {
namespace {

constexpr double kAvrAdcRead = 13.0 * 128.0 / 16e6;  // 13 ADC clocks at 16 MHz / 128, s
constexpr double kTeensyAdcRead = 5e-6;              // s (assumed)
constexpr double kMargin = 0.25;

}  // namespace

PilTarget parse_pil_target(std::string_view name) {
  if (name == "atmega2560") return PilTarget::atmega2560;
  if (name == "cortex-m7") return PilTarget::cortex_m7;
  throw InvalidArgument(
      fmt::format("--target must be atmega2560 or cortex-m7, found '{}'", std::string(name)));
}

const char* to_string(PilTarget target) {
  return target == PilTarget::atmega2560 ? "atmega2560" : "cortex-m7";
}

TargetProfile target_profile(PilTarget target) {
  if (target == PilTarget::atmega2560)
    return {.board = "Arduino MEGA 2560 (ATmega2560)",
            .count_unit = "cycles",
            .clock_hz = 16e6,
            .flash_bytes = 256 * 1024,
            .ram_bytes = 8 * 1024,
            .stack_reserve_bytes = 512,
            .adc_read_s = kAvrAdcRead,
            .margin = kMargin};
  return {.board = "Teensy 4.1 (Cortex-M7)",
          .count_unit = "instructions",
          .clock_hz = 600e6,
          .flash_bytes = 8 * 1024 * 1024,
          .ram_bytes = 1024 * 1024,
          .stack_reserve_bytes = 16 * 1024,
          .adc_read_s = kTeensyAdcRead,
          .margin = kMargin};
}

double min_sample_time(const TargetProfile& target, double counts_per_step,
                       Eigen::Index measurements) {
  require(counts_per_step >= 0.0 && measurements >= 0,
          "min_sample_time: {} {} per step and {} measurements (expected ≥ 0)", counts_per_step,
          target.count_unit, measurements);
  return (counts_per_step / target.clock_hz + double(measurements) * target.adc_read_s) *
         (1.0 + target.margin);
}

std::optional<std::string> sample_time_shortfall(const TargetProfile& target,
                                                 double counts_per_step, Eigen::Index measurements,
                                                 double Ts) {
  const double shortest = min_sample_time(target, counts_per_step, measurements);
  if (Ts >= shortest) return std::nullopt;
  return fmt::format(
      "the {} cannot sample at Ts = {:g} s: its slowest step takes {:g} {} ({:.3g} s at {:g} "
      "MHz), with {} analogRead of {:.3g} s and the {:g}% margin Ts >= {:.3g} s",
      target.board, Ts, counts_per_step, target.count_unit, counts_per_step / target.clock_hz,
      target.clock_hz / 1e6, measurements, target.adc_read_s, 100 * target.margin, shortest);
}

}  // namespace quell::codegen
