// The Teensy 4.1 sketch generated for the 5-DOF H∞ design, compiled on the host as C++ against
// the Arduino / IntervalTimer / AccelStepper mocks of examples/codegen/mock (warning-free), and
// run for a few timer ticks on a fake ADC.
// Oracle: quell itself, independently of the sketch's float code: SensorChain::displacement of
// the delayed counts, the realization in double (StateSpaceController), and
// quell::hardware::actuator_command for the commanded acceleration (the mock motor is at rest),
// or "stop" where it reports the torque infeasible; the commanded acceleration's table torque
// equals the requested one within the float32 bound of float32_error_bound.hpp.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "codegen/codegen_fixture.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/float32_error_bound.hpp"
#include "quell/codegen/teensy_sketch.hpp"
#include "quell/hardware/actuator_command.hpp"
#include "quell/hardware/motor_file.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/simulation/sampled_controller.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/thesis_designs.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

constexpr Eigen::Index kDelay = 2;  // samples of loop delay in the sketch
constexpr int kStepsPerRev = 2000;  // the sketch's default
// The table look-up in float: relative rounding of a few float ulps (6e-8 each).
constexpr double kTableRounding = 1e-6;

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  EXPECT_EQ(pclose(pipe), 0) << command;
  return out;
}

codegen::CompileResult build(const std::string& compiler, std::vector<std::string> flags,
                             const std::vector<std::filesystem::path>& sources,
                             const std::filesystem::path& output) {
  std::vector<std::string> all = codegen::strict_c99_flags();
  if (compiler == "g++") all = {"-std=c++17", "-Wall", "-Wextra", "-Wpedantic", "-Werror"};
  all.insert(all.end(), flags.begin(), flags.end());
  return codegen::compile_c({.compiler = compiler, .flags = all}, sources, output);
}

// The two boards' sketches: the Teensy 4.1's (IntervalTimer) and the MEGA 2560's (Timer1 CTC
// interrupt; examples/codegen/mock/avr: OCR1A records the period, ISR registers the tick).
struct Board {
  const char* name;
  codegen::TeensySketch (*make)(const codegen::GeneratedCode&, const hardware::StepperMotor&,
                                const hardware::SensorChain&, const codegen::TeensySketchOptions&);
};

class ArduinoSketch : public ::testing::TestWithParam<Board> {};

TEST_P(ArduinoSketch, CompilesOnTheHostMockAndCommandsTheMotors) {
  const testing::TempDir dir;
  const testing::ThesisDesign design = testing::five_dof_hinf();
  const auto r = codegen::realize_controller(design.controller, {.Ts = design.Ts});
  const codegen::GeneratedCode code = codegen::emit_c99(r, {.prefix = "five_dof"});
  // A 10:1 gear instead of 100:1 (joint limit 70 N·m), so that the controller's ramp to ~100 N·m
  // under a full-scale reading also asks for torques the motor cannot give.
  hardware::StepperMotor motor =
      hardware::read_stepper_motor(testing::example("motors/mst342c02.yaml").string());
  motor.gear_ratio = 10.0;
  const hardware::SensorChain sensor =
      hardware::read_sensor_chain(testing::example("sensors/bk4370_arduino.yaml").string());
  const codegen::TeensySketch sketch =
      GetParam().make(code, motor, sensor, {.delay_samples = kDelay});
  testing::write_code(code, dir.path());
  for (const auto& [name, text] : sketch.files) std::ofstream(dir.path() / name) << text;
  const std::string mock = fmt::format("-I{}", testing::example("codegen/mock").string());
  const std::string include = fmt::format("-I{}", dir.path().string());
  const auto p = [&](const char* name) { return dir.path() / name; };
  for (const codegen::CompileResult& b :
       {build("g++", {"-x", "c++", mock, include, "-c"}, {p("quell_loop.ino")}, p("sketch.o")),
        build("gcc", {"-c"}, {p("five_dof.c")}, p("controller.o")),
        build("g++", {mock},
              {testing::source_dir() / "tests/codegen/data/sketch_harness.cpp",
               testing::example("codegen/mock/quell_mock.cpp"), p("sketch.o"), p("controller.o")},
              p("harness"))})
    ASSERT_TRUE(b.ok) << b.command << "\n" << b.output;

  std::vector<int> counts{512, 530, 495};
  counts.resize(40, 1023);
  std::istringstream out(run(fmt::format("{} {}", p("harness").string(), fmt::join(counts, " "))));
  std::string word;
  double period_us = 0.0;
  out >> word >> period_us >> word >> word;
  EXPECT_DOUBLE_EQ(period_us, design.Ts * 1e6);

  // The float32 controller differs from the double one by at most this (float32_error_bound).
  const double torque_tolerance =
      codegen::float32_error_bound(r, Eigen::Index(counts.size())).bound *
      std::max(std::abs(sensor.displacement(0)), std::abs(sensor.displacement(1023)));
  StateSpaceController exact(r.controller);
  Vector u;
  int moves = 0, stops = 0;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const double y = k >= std::size_t(kDelay) ? sensor.displacement(counts[k - kDelay]) : 0.0;
    exact.step(Vector::Constant(1, y), u);
    for (Eigen::Index i = 0; i < u.size(); ++i) {
      std::size_t tick = 0, motor_index = 0;
      unsigned long reads = 0;
      std::string action;
      double accel = 0.0;
      long target = 0;
      out >> word >> tick >> word >> reads >> word >> motor_index >> action >> accel >> target;
      ASSERT_EQ(tick, k);
      EXPECT_EQ(reads, k + 1);  // one analogRead per tick
      const hardware::ActuatorCommand c = hardware::actuator_command(motor, u[i], 0.0);
      SCOPED_TRACE(fmt::format("tick {} motor {}: torque {} N m", k, i, u[i]));
      if (!c.feasible) {
        EXPECT_EQ(action, "stop");
        ++stops;
        continue;
      }
      ++moves;
      EXPECT_EQ(action, "move");
      const double last = motor.dynamic.accel_rev_s2[motor.dynamic.accel_rev_s2.size() - 1];
      if (c.max_accel_rev_s2 == last) {
        EXPECT_FLOAT_EQ(accel, last * kStepsPerRev);
        continue;
      }
      // Inside the table the commanded acceleration is where the torque row meets |u|: its
      // torque gives back |u| within the float32 controller's bound and the table's rounding.
      const double delivered =
          hardware::max_torque(motor, 0.0, accel / kStepsPerRev).joint_torque_nm;
      EXPECT_NEAR(delivered, std::abs(u[i]), torque_tolerance + kTableRounding * std::abs(u[i]));
      EXPECT_EQ(target > 0, u[i] >= 0.0);
    }
  }
  std::cout << moves << " moves, " << stops << " stops\n";
  EXPECT_GT(moves, 0);
  EXPECT_GT(stops, 0);  // the full-scale readings ask for more than the motor has
}

INSTANTIATE_TEST_SUITE_P(Boards, ArduinoSketch,
                         ::testing::Values(Board{"teensy41", codegen::teensy41_sketch},
                                           Board{"mega2560", codegen::mega2560_sketch}),
                         [](const ::testing::TestParamInfo<Board>& board) {
                           return std::string(board.param.name);
                         });

// Closed form of Timer1 in CTC mode: OCR1A + 1 = 16 MHz · Ts / N for the first prescaler N whose
// count fits 16 bits: 1 kHz → N = 1, 16000; 148 Hz → N = 8, round(13513.5) = 13514 (6.757 ms).
TEST(Mega2560Sketch, Timer1CompareValueAndPrescaler) {
  const hardware::StepperMotor motor =
      hardware::read_stepper_motor(testing::example("motors/mst342c02.yaml").string());
  const hardware::SensorChain sensor =
      hardware::read_sensor_chain(testing::example("sensors/bk4370_arduino.yaml").string());
  codegen::GeneratedCode code{.prefix = "k", .measurements = 1, .commands = 2, .Ts = 1e-3};
  const auto ino = [&] { return codegen::mega2560_sketch(code, motor, sensor).files[0].second; };
  EXPECT_THAT(ino(), HasSubstr("TCCR1B = (1 << WGM12) | (1 << CS10);  // CTC, prescaler 1"));
  EXPECT_THAT(ino(), HasSubstr("OCR1A = 15999;"));
  EXPECT_THAT(ino(), HasSubstr("ISR(TIMER1_COMPA_vect) { control_tick(); }"));
  EXPECT_THAT(ino(), ::testing::Not(HasSubstr("analogReadResolution")));
  code.Ts = 1.0 / 148.0;
  EXPECT_THAT(ino(), HasSubstr("(1 << CS11);  // CTC, prescaler 8"));
  EXPECT_THAT(ino(), HasSubstr("OCR1A = 13513;"));
  code.Ts = 5.0;
  EXPECT_THAT([&] { (void)ino(); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("longer than Timer1's")));
}

// The MEGA 2560 sketch built by the AVR toolchain itself: avr-g++ -mmcu=atmega2560 -Os in the
// C++ dialect avr-gcc 5.4 has (gnu++11, no standard library), warning-free, against the mocks,
// linked with the float32 controller (avr-gcc, -std=c99), the mocks' state and a main that calls
// setup() and loop() as the Arduino core's does. Oracle: the board's memory (ATmega2560
// datasheet: 256 KiB flash, 8 KiB SRAM) and the controller's own object inside the firmware.
TEST(Mega2560Sketch, CompilesWithAvrGppAndFitsTheBoard) {
  for (const char* tool : {"avr-g++", "avr-gcc", "avr-size"})
    if (!codegen::program_available(tool)) GTEST_SKIP() << tool << " not installed";
  const testing::TempDir dir;
  const testing::ThesisDesign design = testing::five_dof_hinf();
  const auto r = codegen::realize_controller(design.controller, {.Ts = design.Ts});
  const codegen::GeneratedCode code = codegen::emit_c99(r, {.prefix = "five_dof"});
  const codegen::TeensySketch sketch = codegen::mega2560_sketch(
      code, hardware::read_stepper_motor(testing::example("motors/mst342c02.yaml").string()),
      hardware::read_sensor_chain(testing::example("sensors/bk4370_arduino.yaml").string()),
      {.delay_samples = kDelay});
  testing::write_code(code, dir.path());
  for (const auto& [name, text] : sketch.files) std::ofstream(dir.path() / name) << text;
  const auto p = [&](const char* name) { return dir.path() / name; };
  std::ofstream(p("main.cpp")) << "void setup();\nvoid loop();\n"
                                  "int main() {\n  setup();\n  for (;;) loop();\n}\n";
  const std::vector<std::string> cxx{"-mmcu=atmega2560",
                                     "-Os",
                                     "-std=gnu++11",
                                     "-Wall",
                                     "-Wextra",
                                     "-Wpedantic",
                                     "-Werror",
                                     "-I" + testing::example("codegen/mock").string(),
                                     "-I" + dir.path().string()};
  const auto with = [](std::vector<std::string> flags, std::initializer_list<std::string> more) {
    flags.insert(flags.end(), more);
    return flags;
  };
  std::vector<std::string> c99 = codegen::strict_c99_flags();
  c99.insert(c99.end(), {"-mmcu=atmega2560", "-Os", "-c"});
  for (const codegen::CompileResult& b :
       {codegen::compile_c({.compiler = "avr-g++", .flags = with(cxx, {"-x", "c++", "-c"})},
                           {p("quell_loop.ino")}, p("sketch.o")),
        codegen::compile_c({.compiler = "avr-g++", .flags = with(cxx, {"-c"})},
                           {testing::example("codegen/mock/quell_mock.cpp")}, p("mock.o")),
        codegen::compile_c({.compiler = "avr-gcc", .flags = c99}, {p("five_dof.c")},
                           p("controller.o")),
        codegen::compile_c({.compiler = "avr-g++", .flags = with(cxx, {}), .libraries = {"-lm"}},
                           {p("main.cpp"), p("sketch.o"), p("mock.o"), p("controller.o")},
                           p("sketch.elf"))})
    ASSERT_TRUE(b.ok) << b.command << "\n" << b.output;
  const codegen::ObjectSize firmware = codegen::object_size("avr-size", p("sketch.elf"));
  const codegen::ObjectSize sketch_object = codegen::object_size("avr-size", p("sketch.o"));
  const codegen::ObjectSize controller = codegen::object_size("avr-size", p("controller.o"));
  std::cout << fmt::format(
      "MEGA 2560 sketch (avr-g++ -Os): sketch {} B flash, {} B RAM; controller ({} states) {} B "
      "flash, {} B RAM; linked {} B flash, {} B RAM\n",
      sketch_object.flash(), sketch_object.ram(), code.states, controller.flash(), controller.ram(),
      firmware.flash(), firmware.ram());
  EXPECT_GT(sketch_object.flash(), 0);
  EXPECT_GE(firmware.flash(), sketch_object.flash() + controller.flash());
  EXPECT_LE(firmware.flash(), 256 * 1024);
  EXPECT_LE(firmware.ram(), 8 * 1024);
}

TEST(Mega2560Sketch, RejectsASensorChainThatIsNotTenBit) {
  const hardware::StepperMotor motor =
      hardware::read_stepper_motor(testing::example("motors/mst342c02.yaml").string());
  hardware::SensorChainSpec spec =
      hardware::read_sensor_chain(testing::example("sensors/bk4370_arduino.yaml").string()).spec();
  spec.adc_bits = 12;
  const codegen::GeneratedCode code{.prefix = "k", .measurements = 1, .commands = 2, .Ts = 1e-3};
  EXPECT_THAT([&] { (void)codegen::mega2560_sketch(code, motor, hardware::SensorChain(spec)); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("ADC has 10 bits")));
}

TEST(TeensySketch, RejectsAControllerWithTwoMeasurements) {
  codegen::GeneratedCode code;
  code.measurements = 2;
  code.commands = 1;
  const hardware::StepperMotor motor =
      hardware::read_stepper_motor(testing::example("motors/mst342c02.yaml").string());
  const hardware::SensorChain sensor =
      hardware::read_sensor_chain(testing::example("sensors/bk4370_arduino.yaml").string());
  EXPECT_THAT(
      [&] { (void)codegen::teensy41_sketch(code, motor, sensor); },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("1 measurement (the tip), found 2")));
}

}  // namespace
}  // namespace quell
