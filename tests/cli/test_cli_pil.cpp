// End-to-end tests of `quell pil` (issue 23) on a one-state damping controller: the JSON of the
// issue's interface on both emulated targets, and the bad input (exit 2, one line): a sample time
// the board cannot meet, a missing cross compiler, an unknown target. And issue 23's fixed-point
// code: `quell codegen --fixed-point` and `quell pil --fixed-point`.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "hardware_loop_inputs.hpp"
#include "one_line_errors.hpp"

namespace quell {
namespace {

// Whether every program of the space-separated list is on PATH.
bool installed(const std::string& tools) {
  const std::string line = "for t in " + tools + "; do command -v $t >/dev/null || exit 1; done";
  return std::system(line.c_str()) == 0;
}

// Oracle: the cost model of docs/codegen.md recomputed from the reported count, (N/f + t_adc)
// (1 + 25%) with f = 16 MHz and t_adc = 104 µs (ATmega2560) or f = 600 MHz and 5 µs (Teensy
// 4.1); the deviation from the double design within the float32 bound, and not zero.
TEST_F(CliTest, PilReportsTheCostAndTheDeviationOnBothTargets) {
  file("K.json", testing::kDampingController);
  struct Target {
    const char* name;
    const char* tools;
    const char* count;
    double clock_hz, adc_s;
  };
  for (const Target& t : {Target{"atmega2560", "avr-gcc simavr", "cycles_per_step", 16e6, 104e-6},
                          Target{"cortex-m7", "arm-none-eabi-gcc qemu-system-arm",
                                 "instructions_per_step", 600e6, 5e-6}}) {
    if (!installed(t.tools)) {
      std::cout << t.tools << " not installed: " << t.name << " skipped\n";
      continue;
    }
    const CliResult run = quell(std::string("pil K.json --target ") + t.name + " --ts 0.01 --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const auto r = nlohmann::json::parse(run.out);
    const double count = r[t.count].get<double>();
    EXPECT_GT(count, 0.0) << t.name;
    EXPECT_NEAR(r["min_ts_s"].get<double>(), (count / t.clock_hz + t.adc_s) * 1.25, 1e-15);
    EXPECT_GT(r["flash_bytes"].get<int>(), 0);
    EXPECT_GT(r["ram_bytes"].get<int>(), 0);
    EXPECT_GT(r["max_abs_deviation"].get<double>(), 0.0);
    EXPECT_LE(r["max_abs_deviation"].get<double>(), r["float32_error_bound"].get<double>());
    EXPECT_EQ(r["samples"].get<int>(), 200);
  }
}

TEST_F(CliTest, PilBadInputIsOneLine) {
  file("K.json", testing::kDampingController);
  std::vector<BadInputCase> cases{
      {"pil K.json --target pic16 --ts 0.01", "--target must be atmega2560 or cortex-m7"},
      {"pil K.json --target atmega2560 --ts 0.01 --cc quell-no-such-gcc",
       "quell-no-such-gcc not found: install gcc-avr avr-libc simavr"},
      {"pil K.json --target atmega2560", "is continuous: give --ts"},
      {"pil K.json --target atmega2560 --ts 0.01 --double", "avr-gcc's double is 32-bit"}};
  if (installed("avr-gcc simavr"))
    cases.push_back({"pil K.json --target atmega2560 --ts 1e-4",
                     "the Arduino MEGA 2560 (ATmega2560) cannot sample at Ts = 0.0001 s"});
  for (const BadInputCase& c : cases)
    expect_one_line_errors({c}, [&](const std::string& args) { return quell(args); });
}

// Oracle: the first-order rounding bound is linear in the unit roundoff: in double (2⁻⁵³ for
// float's 2⁻²⁴) it is the float32 bound × 2⁻²⁹.
TEST_F(CliTest, PilDoubleOnTheCortexM7IsWithinTheScaledBound) {
  if (!installed("arm-none-eabi-gcc qemu-system-arm")) GTEST_SKIP() << "QEMU not installed";
  file("K.json", testing::kDampingController);
  const CliResult run = quell("pil K.json --target cortex-m7 --ts 0.01 --double --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["precision"], "float64");
  EXPECT_LE(r["max_abs_deviation"].get<double>(),
            r["float32_error_bound"].get<double>() * std::ldexp(1.0, -29));
}

// Oracle: the double design in the same sampled loop (quell hil's comparison): the emulated
// processor, fed the measurements of the host float32 loop, gives the host's commands (bit for
// bit on both targets here), so its loop is within issue 8's 1% of the design's peak tip.
TEST_F(CliTest, PilClosesTheLoopWithThePlantOnTheHost) {
  file("K.json", testing::kDampingController);
  file("plant.json", testing::kOneModePlant);
  file("d.csv", testing::held_force_csv(1001, 1e-3));
  for (const auto& [target, tools] :
       {std::pair{"atmega2560", "avr-gcc simavr"},
        std::pair{"cortex-m7", "arm-none-eabi-gcc qemu-system-arm"}}) {
    if (!installed(tools)) continue;
    const CliResult run = quell(std::string("pil K.json plant.json --disturbance d.csv --target ") +
                                target + " --ts 0.001 --delay 0.001 --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const auto loop = nlohmann::json::parse(run.out)["loop"];
    EXPECT_EQ(loop["samples"].get<int>(), 1001) << target;
    EXPECT_TRUE(loop["emulated_equals_host"].get<bool>()) << target;
    EXPECT_EQ(loop["max_command_difference_host"].get<double>(), 0.0) << target;
    EXPECT_LE(loop["relative_to_peak"].get<double>(), 0.01) << target;
    EXPECT_GT(loop["peak_output"].get<double>(), 0.0) << target;
  }
}

// Oracle: the same cost model as quell pil: at Ts = 0.1 ms the ATmega2560's analogRead alone
// (104 µs) with the 25% margin exceeds Ts, so codegen warns and still writes the code.
TEST_F(CliTest, CodegenWarnsWhenTheBoardCannotMeetTs) {
  if (!installed("avr-gcc simavr")) GTEST_SKIP() << "avr-gcc or simavr not installed";
  file("K.json", testing::kDampingController);
  const CliResult run =
      quell("codegen K.json --ts 1e-4 --target c99 --board atmega2560 -o gen --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_GT(r["board_min_ts_s"].get<double>(), 1e-4);
  ASSERT_EQ(r["warnings"].size(), 1u);
  EXPECT_THAT(r["warnings"][0].get<std::string>(),
              ::testing::HasSubstr("cannot sample at Ts = 0.0001 s"));
  EXPECT_THAT(run.err, ::testing::HasSubstr("codegen: warning: the Arduino MEGA 2560"));
  EXPECT_TRUE(fs::exists(dir_ / "gen" / "quell_controller.c"));
}

// Oracle: Timer1's closed form at 1 kHz (OCR1A + 1 = 16 MHz · 1 ms, prescaler 1) and the board
// check of the MEGA target on simavr (Ts = 1 ms > the damping controller's Ts_min).
TEST_F(CliTest, CodegenMega2560TargetWritesTheSketchAndChecksTheBoard) {
  file("K.json", testing::kDampingController);
  const CliResult run =
      quell("codegen K.json --ts 0.001 --target mega2560 --delay 0.002 -o gen --json --motor '" +
            kSource + "/examples/motors/mst342c02.yaml' --sensor '" + kSource +
            "/examples/sensors/bk4370_arduino.yaml'");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  ASSERT_EQ(r["files"].size(), 4u);
  std::ifstream ino(dir_ / "gen" / "quell_loop.ino");
  const std::string text{std::istreambuf_iterator<char>(ino), {}};
  EXPECT_THAT(text, ::testing::HasSubstr("OCR1A = 15999;"));
  EXPECT_THAT(text, ::testing::HasSubstr("#define LOOP_DELAY_SAMPLES 2"));
  if (installed("avr-gcc simavr")) {
    EXPECT_EQ(r["board"], "atmega2560");
    EXPECT_LT(r["board_min_ts_s"].get<double>(), 1e-3);
    EXPECT_TRUE(r["warnings"].empty());
  }
}

// Oracle: the interface's keys for the fixed-point code too, the emulated Q15 / Q31 commands
// within the fixed-point bound quell predicts, and the cost model recomputed from the count.
TEST_F(CliTest, PilFixedPointReportsTheInterfaceKeysWithinItsBound) {
  file("K.json", testing::kDampingController);
  if (!installed("avr-gcc simavr")) GTEST_SKIP() << "simavr not installed";
  for (const char* format : {"q15", "q31"}) {
    const CliResult run = quell(
        fmt::format("pil K.json --target atmega2560 --ts 0.01 --fixed-point {} --json", format));
    ASSERT_EQ(run.status, 0) << run.err;
    const auto r = nlohmann::json::parse(run.out);
    EXPECT_EQ(r["precision"], format);
    const double cycles = r["cycles_per_step"].get<double>();
    EXPECT_GT(cycles, 0.0);
    EXPECT_NEAR(r["min_ts_s"].get<double>(), (cycles / 16e6 + 104e-6) * 1.25, 1e-15);
    EXPECT_GT(r["flash_bytes"].get<int>(), 0);
    EXPECT_GT(r["ram_bytes"].get<int>(), 0);
    EXPECT_GT(r["max_abs_deviation"].get<double>(), 0.0);
    EXPECT_LE(r["max_abs_deviation"].get<double>(), r["fixed_point_error_bound"].get<double>());
  }
  expect_one_line_errors({{"pil K.json --target atmega2560 --ts 0.01 --fixed-point q15 --double",
                           "--double and --fixed-point q15 exclude each other"}},
                         [&](const std::string& args) { return quell(args); });
}

// Oracle: the contract of codegen --fixed-point: integer code only (no float in it), the word of
// the format, the exponents of the one state, one measurement and one command, the predicted
// error positive and above the float32 code's (Q15 keeps 15 bits, float 24) or below it (Q31).
TEST_F(CliTest, CodegenFixedPointWritesIntegerCodeAndItsScaling) {
  file("K.json", testing::kDampingController);
  for (const char* format : {"q15", "q31"}) {
    const CliResult run = quell(fmt::format(
        "codegen K.json --ts 0.001 --target c99 --fixed-point {0} -o {0} --json", format));
    ASSERT_EQ(run.status, 0) << run.err;
    const auto r = nlohmann::json::parse(run.out);
    const auto& f = r["fixed_point"];
    EXPECT_EQ(f["format"], format);
    EXPECT_EQ(f["state_exponents"].size(), 1u);
    EXPECT_EQ(f["input_exponents"], nlohmann::json::array({0}));
    EXPECT_EQ(f["output_exponents"].size(), 1u);
    const double bound = f["error_bound"].get<double>();
    EXPECT_GT(bound, 0.0);
    const double float32_bound = r["float32_error_bound"].get<double>();
    EXPECT_EQ(bound > float32_bound, std::string(format) == "q15")
        << bound << " vs " << float32_bound;
    std::ifstream in(dir_ / format / "quell_controller.c");
    const std::string source((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(source.find(std::string(format) == "q15" ? "int16_t" : "int32_t"), std::string::npos);
    EXPECT_EQ(source.find("float"), std::string::npos);
  }
}

TEST_F(CliTest, CodegenFixedPointBadInputIsOneLine) {
  file("K.json", testing::kDampingController);
  file("unstable.json", R"({"A": 1, "B": 1, "C": 1, "D": 0})");
  ASSERT_EQ(quell("codegen K.json --ts 0.001 --target c99 --fixed-point q15 -o q15").status, 0);
  file("d.csv", "t,d\n0,0\n0.001,0\n");
  expect_one_line_errors(
      {{"codegen K.json --ts 0.001 --target c99 --fixed-point q7 -o gen",
        "unknown format 'q7', expected one of q15, q31"},
       {"codegen unstable.json --ts 0.001 --target c99 --fixed-point q15 -o gen",
        "cannot be scaled: the states m1 belong to marginal or unstable modes"},
       {"codegen K.json --ts 0.001 --target c99 --fixed-point q15 --headroom 0.5 -o gen",
        "the headroom must be finite and >= 1, found 0.5"},
       {"codegen K.json --ts 0.001 --fixed-point q15 --target teensy41 -o gen",
        "--fixed-point writes C99 only"},
       {"hil K.json K.json --generated q15 --disturbance d.csv",
        "q15 holds q15 code; quell hil runs float32 code"}},
      [&](const std::string& args) { return quell(args); });
}

// Oracle: the host build of the same integer code in the same loop: the emulated Q15 / Q31
// commands equal it bit for bit at every sample (so the emulated loop is that loop); with the
// measurement range set to twice the float32 loop's peak tip, both stay within the issue's 1%
// of the peak (measured: Q15 2.9e-4, Q31 8.8e-9; float32 5.5e-7).
TEST_F(CliTest, PilFixedPointClosesTheLoopBitForBit) {
  if (!installed("avr-gcc simavr")) GTEST_SKIP() << "simavr not installed";
  file("K.json", testing::kDampingController);
  file("plant.json", testing::kOneModePlant);
  file("d.csv", testing::held_force_csv(1001, 1e-3));
  const std::string loop =
      "pil K.json plant.json --disturbance d.csv --target atmega2560 --ts 0.001 --delay 0.001";
  const CliResult in_float = quell(loop + " --json");
  ASSERT_EQ(in_float.status, 0) << in_float.err;
  const double peak = nlohmann::json::parse(in_float.out)["loop"]["peak_output"].get<double>();
  for (const char* format : {"q15", "q31"}) {
    const CliResult run = quell(
        fmt::format("{} --fixed-point {} --input-range {:.17g} --json", loop, format, 2 * peak));
    ASSERT_EQ(run.status, 0) << run.err;
    const auto r = nlohmann::json::parse(run.out)["loop"];
    std::cout << format << " in the loop: tip deviation " << r["relative_to_peak"]
              << " of the peak, efforts " << r["effort_relative_to_peak"] << "\n";
    EXPECT_TRUE(r["emulated_equals_host"].get<bool>()) << format;
    EXPECT_EQ(r["max_command_difference_host"].get<double>(), 0.0) << format;
    EXPECT_LE(r["relative_to_peak"].get<double>(), 0.01) << format;
  }
}

// Without --input-range the plant's loop scales the code: the ℓ1 bounds of the closed loop from
// the disturbance (its file's peak) to the controller's states, commands and measurements.
TEST_F(CliTest, PilFixedPointScaledFromTheClosedLoop) {
  if (!installed("avr-gcc simavr")) GTEST_SKIP() << "simavr not installed";
  file("K.json", testing::kDampingController);
  file("plant.json", testing::kOneModePlant);
  file("d.csv", testing::held_force_csv(1001, 1e-3));
  const std::string loop =
      "pil K.json plant.json --disturbance d.csv --target atmega2560 --ts 0.001 --delay 0.001";
  for (const char* format : {"q15", "q31"}) {
    const CliResult run = quell(fmt::format("{} --fixed-point {} --json", loop, format));
    ASSERT_EQ(run.status, 0) << run.err;
    const auto report = nlohmann::json::parse(run.out);
    const auto r = report["loop"];
    std::cout << format << " scaled in the loop: tip deviation " << r["relative_to_peak"]
              << " of the peak, efforts " << r["effort_relative_to_peak"] << "\n";
    EXPECT_TRUE(report["fixed_point_scaled_in_loop"].get<bool>());
    EXPECT_TRUE(r["emulated_equals_host"].get<bool>()) << format;
    EXPECT_LE(r["relative_to_peak"].get<double>(), 0.01) << format;
  }
  const CliResult both =
      quell(loop + " --fixed-point q15 --input-range 1 --disturbance-range 1 --json");
  EXPECT_EQ(both.status, 2);
  EXPECT_THAT(both.err, ::testing::HasSubstr(
                            "--input-range (the open-loop scaling) and --disturbance-range"));
}

}  // namespace
}  // namespace quell
