// Tests of the sensor chain of thesis §5.1 on examples/sensors/bk4370_arduino.yaml: the Fig. 5.2
// network against a hand calculation by Kirchhoff's current law, −5…+5 V into the 10-bit ADC's
// range, the counts → displacement round trip within one quantization step, seeded noise, and
// the file's error messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "quell/base/error.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "thrown_message.hpp"

namespace quell::hardware {
namespace sensor_chain_test {
namespace {

using ::testing::HasSubstr;

// The hand values are ratios of small integers: a few ulps.
constexpr double kHandTol = 1e-12;

const SensorChain& chain() {
  static const SensorChain c =
      read_sensor_chain(std::string(QUELL_SOURCE_DIR) + "/examples/sensors/bk4370_arduino.yaml");
  return c;
}

// Oracle: KCL at the ADC node v with R1 = 50 kΩ from the input, R2 = 3 MΩ to ground and
// R3 = 50 kΩ from the 5 V supply: (v_in − v)/R1 + (5 − v)/R3 − v/R2 = 0, so
// v = (v_in/R1 + 5/R3)/(1/R1 + 1/R2 + 1/R3), with 1/R1 + 1/R2 + 1/R3 = 121/3e6 S:
// gain = (1/50e3)/(121/3e6) = 60/121, offset = 5·60/121 = 300/121 V; −5 V → 0 V,
// +5 V → 600/121 = 4.9587 V; at −5 V the input drives −(5 − 0)/50 kΩ = −0.1 mA (the thesis's
// "maximum current drawn would be 0.1 milliamp").
TEST(ResistorNetwork, Figure52MatchesTheHandCalculation) {
  const ResistorNetwork& net = chain().spec().network;
  const NetworkMap map = network_map(net);
  EXPECT_NEAR(map.gain, 60.0 / 121.0, kHandTol);
  EXPECT_NEAR(map.offset, 300.0 / 121.0, kHandTol);
  const NetworkSolution low = solve_network(net, -5.0), high = solve_network(net, 5.0);
  EXPECT_NEAR(low.output_v, 0.0, kHandTol);
  EXPECT_NEAR(high.output_v, 600.0 / 121.0, kHandTol);
  EXPECT_NEAR(low.input_current_a, -1e-4, 1e-16);
  ASSERT_EQ(low.nodes, std::vector<std::string>{"adc"});
}

// Oracle: a two-node ladder solved by hand: input —R— a —R— b —R— ground gives
// v_a = 2/3 v_in, v_b = 1/3 v_in (a voltage divider in series).
TEST(ResistorNetwork, SolvesAMultiNodeLadder) {
  const ResistorNetwork ladder{
      .supply_v = 0.0,
      .output = "b",
      .resistors = {{"Ra", 1e3, "input", "a"}, {"Rb", 1e3, "a", "b"}, {"Rc", 1e3, "b", "ground"}}};
  const NetworkSolution s = solve_network(ladder, 3.0);
  EXPECT_NEAR(s.voltages[0], 2.0, kHandTol);
  EXPECT_NEAR(s.output_v, 1.0, kHandTol);
  EXPECT_NEAR(s.input_current_a, 1e-3, 1e-15);
}

// Oracle: the contract: a node pair with no path to a fixed node makes G singular; an output
// that is not a free node; a non-positive resistance.
TEST(ResistorNetwork, RejectsFloatingNodesAndBadValues) {
  ResistorNetwork floating{.supply_v = 5.0,
                           .output = "adc",
                           .resistors = {{"R1", 1e3, "input", "adc"}, {"R2", 1e3, "x", "y"}}};
  EXPECT_THROW((void)network_map(floating), InvalidArgument);
  ResistorNetwork wrong_output = floating;
  wrong_output.resistors.pop_back();
  wrong_output.output = "ground";
  EXPECT_THROW((void)network_map(wrong_output), InvalidArgument);
  ResistorNetwork negative = wrong_output;
  negative.output = "adc";
  negative.resistors[0].ohms = -1.0;
  EXPECT_THROW((void)network_map(negative), InvalidArgument);
}

// Oracle: the ADC truncates V·1024/5: −5 mm → 0 V → 0; 0 mm → 300/121 V → ⌊507.77⌋ = 507;
// +5 mm → 600/121 V → ⌊1015.54⌋ = 1015: the whole ±5 V lands inside 0…1023.
TEST(SensorChain, MapsTheAmplifierRangeIntoTheAdc) {
  EXPECT_EQ(chain().read(-0.005).counts, 0);
  EXPECT_EQ(chain().read(0.0).counts, 507);
  EXPECT_EQ(chain().read(0.005).counts, 1015);
  EXPECT_FALSE(chain().read(0.005).clipped);
  EXPECT_NEAR(chain().read(0.001).amplifier_v, 1.0, kHandTol);  // 1 mm ↔ 1000 mV
  const SensorReading over = chain().read(0.006);
  EXPECT_TRUE(over.clipped);
  EXPECT_EQ(over.amplifier_v, 5.0);
  EXPECT_EQ(over.counts, 1015);
  EXPECT_EQ(chain().spec().sample_rate_hz, 148.0);
}

// Oracle: one count is 5/1024 V at the ADC, i.e. (5/1024)/(60/121)/1000 m = 9.847 µm; the
// inverse at the bin's middle is within half of it of every displacement inside the range
// (2000 seeded uniform displacements in ±5 mm), and counts → displacement → counts is exact.
TEST(SensorChain, CountsRoundTripWithinOneQuantizationStep) {
  const double step = 5.0 / 1024.0 / (60.0 / 121.0) / 1000.0;
  EXPECT_NEAR(chain().quantization_step_m(), step, 1e-18);
  std::mt19937_64 generator(42);
  std::uniform_real_distribution<double> uniform(-0.005, 0.005);
  for (int i = 0; i < 2000; ++i) {
    const double d = uniform(generator);
    const std::int64_t c = chain().read(d).counts;
    EXPECT_LE(std::abs(chain().displacement(c) - d), step / 2 + 1e-15) << d;
    EXPECT_EQ(chain().read(chain().displacement(c)).counts, c);
  }
  EXPECT_NEAR(chain().lowest_displacement_m(), -0.005, 1e-15);
  EXPECT_THROW((void)chain().displacement(1024), InvalidArgument);
  EXPECT_THROW((void)chain().displacement(-1), InvalidArgument);
}

// Oracle: the error of a noisy, quantized reading of a slow sine has the variance of the noise
// plus that of uniform quantization, σ² = (σ_n/S)² + step²/12 (σ_n = 2 mV, S = 1000 V/m:
// 2 µm; step 9.85 µm: 2.84 µm; total 3.48 µm), to 5 % with 7400 samples; the same seed
// gives the same samples, another seed others.
TEST(SensorChain, SeededNoiseHasTheStatedSpread) {
  const Eigen::Index n = 50001;
  const Vector t = Vector::LinSpaced(n, 0.0, 50.0);
  const Vector x = 0.004 * (2.0 * std::numbers::pi * 0.37 * t.array()).sin();
  const TimeSeries truth(t, x, "x");
  const SampledMeasurement m = measure(chain(), truth, 1);
  ASSERT_EQ(m.counts.samples(), 7401);
  EXPECT_NEAR(m.counts.sample_time(), 1.0 / 148.0, 1e-12);
  const Vector samples = resample(truth, m.displacement.t()).values().col(0);
  const Vector error = m.displacement.values().col(0) - samples;
  const double step = chain().quantization_step_m();
  const double expected = std::sqrt(std::pow(0.002 / 1000.0, 2) + step * step / 12.0);
  const double spread = std::sqrt(error.squaredNorm() / double(error.size()));
  EXPECT_NEAR(spread, expected, 0.05 * expected);
  EXPECT_EQ(measure(chain(), truth, 1).counts.values(), m.counts.values());
  EXPECT_NE(measure(chain(), truth, 2).counts.values(), m.counts.values());
}

// Oracle: the forward chain (measure) and its inverse over a record round-trip within half a
// quantization step for a noise-free chain, at every frequency up to the record's Nyquist
// frequency (the chain is static): a 0.5 Hz and a 70 Hz sine (148 Hz sampling) alike; the
// inverse agrees with measure's own estimate; bad counts name their column and sample.
TEST(SensorChain, InverseOfARecordRoundTripsWithinHalfAStepUpToNyquist) {
  SensorChainSpec spec = chain().spec();
  spec.noise_v = 0.0;
  const SensorChain quiet(spec);
  const double step = quiet.quantization_step_m();
  for (const double f : {0.5, 70.0}) {
    SCOPED_TRACE(f);
    const Vector t = Vector::LinSpaced(1481, 0.0, 10.0);
    const TimeSeries truth(t, Vector(0.004 * (2.0 * std::numbers::pi * f * t.array()).sin()), "x");
    const SampledMeasurement m = measure(quiet, truth, 1);
    const Matrix back = displacement_of_counts(quiet, m.counts, {"counts"}).values();
    EXPECT_EQ(back, m.displacement.values());
    const Vector samples = resample(truth, m.counts.t()).values().col(0);
    EXPECT_LE((back.col(0) - samples).cwiseAbs().maxCoeff(), step / 2 + 1e-15);
  }
  Matrix bad = Matrix::Constant(20, 2, 512.0);
  bad(16, 1) = 1024.5;
  const TimeSeries record(Vector::LinSpaced(20, 0.0, 1.0), bad,
                          std::vector<std::string>{"force", "tip"});
  EXPECT_THAT(quell::testing::thrown_message<InvalidArgument>(
                  [&] { (void)displacement_of_counts(chain(), record, {"tip"}); }),
              HasSubstr("column 'tip', sample 17: expected ADC counts 0..1023, found 1024.5"));
  // The other columns are left as they are (the force is not counts).
  const TimeSeries force = displacement_of_counts(chain(), record, {});
  EXPECT_EQ(force.values(), bad);
  EXPECT_THROW((void)displacement_of_counts(chain(), record, {"nope"}), InvalidArgument);
}

// Oracle: the contract of sensor_file.hpp (file, line, field in the message).
TEST(SensorFile, BadInputNamesFileLineAndField) {
  const std::string valid = R"(name: s
amplifier: {sensitivity_v_per_m: 1000, range_v: 5}
network:
  supply_v: 5
  output: adc
  resistors:
    - {name: R1, ohms: 50e3, between: [input, adc]}
    - {name: R3, ohms: 50e3, between: [supply, adc]}
adc: {bits: 10, reference_v: 5, sample_rate_hz: 148}
)";
  EXPECT_EQ(parse_sensor_chain(valid, "s.yaml").network().gain, 0.5);
  const auto error_of = [&](const std::string& from, const std::string& to) {
    std::string text = valid;
    text.replace(text.find(from), from.size(), to);
    try {
      (void)parse_sensor_chain(text, "s.yaml");
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error_of("ohms: 50e3, between: [supply", "ohms: -1, between: [supply"),
              HasSubstr("s.yaml:8:"));
  EXPECT_THAT(error_of("ohms: 50e3, between: [supply", "ohms: -1, between: [supply"),
              HasSubstr("network.resistors[1].ohms: must be > 0"));
  EXPECT_THAT(error_of("bits: 10", "bits: 10.5"), HasSubstr("adc.bits: expected a whole number"));
  EXPECT_THAT(error_of("range_v: 5}", "range_v: 5, gain: 2}"), HasSubstr("s.yaml:2:"));
  EXPECT_THAT(error_of("range_v: 5}", "range_v: 5, gain: 2}"),
              HasSubstr("amplifier.gain: unknown key"));
  // R3 to ground instead of the supply: ±5 V → ±2.5 V, half outside the ADC.
  EXPECT_THAT(error_of("between: [supply, adc]", "between: [ground, adc]"),
              HasSubstr("outside the ADC's 0…5 V"));
  // A byte that is not UTF-8 (the fuzz finding fuzz/regressions/sensor: the output node echoed
  // by the network's check): refused where it is, line 5 column 12, before yaml-cpp reads it.
  EXPECT_EQ(error_of("output: adc",
                     "output: a\xC0"
                     "c"),
            "s.yaml:5:12: yaml: byte 0xC0 is not UTF-8 text");
  EXPECT_EQ(error_of("name: s", "name: s\xC3"), "s.yaml:1:8: yaml: byte 0xC3 is not UTF-8 text");
}

}  // namespace
}  // namespace sensor_chain_test
}  // namespace quell::hardware
