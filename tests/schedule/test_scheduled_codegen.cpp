// The generated C of a scheduled controller (docs/codegen.md "A scheduled controller"): the
// q2 × q3 schedule of examples/three_link discretized at 1 kHz, emitted, compiled for the host and
// run along a pose path against the library's scheduled controller in double; on the emulated
// ATmega2560 and Cortex-M7 (quell pil's machinery) when their tools are installed, bit for bit
// the host's commands. Oracles: the
// point designs (c2d of lqg_regulator at a grid point, to the bit), the frozen-time float32 bound
// (scheduled_float32_bound.hpp) that the compiled run must meet and not exceed by more than 10⁴,
// the clamp (a pose beyond the grid is its edge).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/compiled_controller.hpp"
#include "quell/codegen/controller_realization.hpp"
#include "quell/codegen/host_in_the_loop.hpp"
#include "quell/codegen/processor_in_the_loop.hpp"
#include "quell/codegen/scheduled_c99_emitter.hpp"
#include "quell/codegen/scheduled_float32_bound.hpp"
#include "quell/control/lqg.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/schedule/discrete_schedule.hpp"
#include "quell_test/temp_dir.hpp"
#include "three_link_schedule.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using testing::kThreeLinkDegree;
using testing::matrices_near;
using testing::TempDir;
using testing::thrown_message;

constexpr double kTs = 1e-3;
constexpr Eigen::Index kSamples = 2000;

const DiscreteSchedule& three_link_discrete() {
  static const DiscreteSchedule d = discretize_schedule(testing::ThreeLink{}.schedule(), kTs);
  return d;
}

// The measurements of quell pil's test sequence (uniform in [−1, 1), seed 5489), then q2 from 0
// to 30° and back and q3 from 0 to 15° and back twice as fast (every cell, edge and corner).
Matrix pose_path(Eigen::Index measurements, Eigen::Index samples) {
  Matrix y(samples, measurements + 2);
  y.leftCols(measurements) = codegen::pil_test_sequence(measurements, samples);
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double s = double(k) / double(samples - 1);  // 0 … 1
    const double q2 = 1.0 - std::abs(2.0 * s - 1.0);   // 0 → 1 → 0
    const double q3 = 1.0 - std::abs(2.0 * std::fmod(2.0 * s, 1.0) - 1.0);
    y(k, measurements) = 30 * kThreeLinkDegree * q2;
    y(k, measurements + 1) = 15 * kThreeLinkDegree * q3;
  }
  return y;
}

void write(const TempDir& dir, const codegen::GeneratedCode& code) {
  std::ofstream(dir / code.header_name) << code.header;
  std::ofstream(dir / code.source_name) << code.source;
}

TEST(DiscreteSchedule, IsThePointDesignDiscretizedAtAGridPointAndClampedOutside) {
  const ScheduledController c = testing::ThreeLink{}.schedule();
  const DiscreteSchedule& d = three_link_discrete();
  for (std::size_t i = 0; i < c.plants.size(); ++i) {
    const StateSpace point =
        c2d(lqg_regulator(c.plants[i], c.K[i], c.L[i]), kTs, {.method = Discretization::zoh});
    const StateSpace k = discrete_controller_at(d, grid_point(d.grid, i));
    EXPECT_TRUE(matrices_near(k.A(), point.A(), 0.0)) << i;
    EXPECT_TRUE(matrices_near(k.B(), point.B(), 0.0)) << i;
    EXPECT_TRUE(matrices_near(k.C(), point.C(), 0.0)) << i;
  }
  // between the points it interpolates the point controllers, not the plant and gains: at the
  // cell's centre it differs from the library's continuous scheduled controller discretized there
  // at second order in the step (the products B K, L C of interpolated factors)
  const std::vector<double> centre{7.5 * kThreeLinkDegree, 7.5 * kThreeLinkDegree};
  const StateSpace between = discrete_controller_at(d, centre);
  const StateSpace continuous =
      c2d(scheduled_controller_at(c, centre), kTs, {.method = Discretization::zoh});
  const Matrix I = Matrix::Identity(between.nx(), between.nx());
  const double relative = (between.A() - continuous.A()).norm() / (continuous.A() - I).norm();
  std::cout << "at the cell centre: |A_interpolated - A_c2d| / |A_c2d - I| = " << relative << "\n";
  EXPECT_GT(relative, 0.0);
  EXPECT_LT(relative, 1e-2);
  const StateSpace beyond = discrete_controller_at(d, {40 * kThreeLinkDegree, -1.0});
  const StateSpace edge = discrete_controller_at(d, {30 * kThreeLinkDegree, 0.0});
  EXPECT_TRUE(matrices_near(beyond.A(), edge.A(), 0.0));
}

TEST(ScheduledCodegen, CompiledScheduleFollowsTheDoubleOneAlongAPoseWithinItsFloat32Bound) {
  const DiscreteSchedule& d = three_link_discrete();
  const codegen::GeneratedCode code = codegen::emit_scheduled_c99(d, {.prefix = "sched"});
  EXPECT_EQ(code.measurements, 4 + 2);
  EXPECT_EQ(code.multiply_adds, 4 * ((3 + 14) * (14 + 4) + 3 + 14));  // 4 corners of a dense step
  const TempDir dir;
  write(dir, code);
  // the generated C passes the strict warnings
  const codegen::CompileResult strict = codegen::compile_c({.compiler = "cc",
                                                            .flags =
                                                                [] {
                                                                  auto f =
                                                                      codegen::strict_c99_flags();
                                                                  f.push_back("-c");
                                                                  return f;
                                                                }()},
                                                           {dir / "sched.c"}, dir / "sched.o");
  EXPECT_TRUE(strict.ok) << strict.output;
  codegen::CompiledController compiled(dir.path(), "sched", kTs, code.measurements, code.commands);
  ScheduledSampledController reference(d);
  const Matrix y = pose_path(4, kSamples);
  const codegen::ControllerDeviation dev = codegen::controller_deviation(reference, compiled, y);
  const codegen::ScheduledFloat32Bound bound =
      codegen::scheduled_float32_error_bound(d, 1, kSamples);
  const double allowed = bound.bound * y.leftCols(4).cwiseAbs().maxCoeff();
  std::cout << "max |u_float32 - u_double| = " << dev.max_command_deviation << ", bound " << allowed
            << " (frozen " << bound.frozen << " x " << bound.inflation << " over " << bound.poses
            << " poses), ratio " << allowed / dev.max_command_deviation << "\n";
  EXPECT_GT(dev.max_command_deviation, 0.0) << "float32 rounds";
  EXPECT_LE(dev.max_command_deviation, allowed);
  EXPECT_LE(allowed, 1e4 * dev.max_command_deviation) << "the bound is not vacuous";
}

TEST(ScheduledCodegen, RefusesAScheduleWithoutAControllerPerPointAndABadPrefix) {
  DiscreteSchedule d = three_link_discrete();
  EXPECT_THAT(thrown_message<InvalidArgument>(
                  [&] { (void)codegen::emit_scheduled_c99(d, {.prefix = "2k"}); }),
              HasSubstr("prefix '2k' is not a C identifier"));
  d.controllers.pop_back();
  EXPECT_THAT(thrown_message<InvalidArgument>(
                  [&] { (void)codegen::emit_scheduled_c99(d, {.prefix = "k"}); }),
              HasSubstr("schedule q2 × q3: 5 controllers for 6 grid points"));
}

TEST(ScheduledCodegen, RunsOnTheEmulatedBoardsAsOnTheHost) {
  const DiscreteSchedule& d = three_link_discrete();
  const codegen::GeneratedCode code = codegen::emit_scheduled_c99(d, {.prefix = "sched"});
  const TempDir dir;
  write(dir, code);
  codegen::CompiledController compiled(dir.path(), "sched", kTs, code.measurements, code.commands);
  const Matrix y = pose_path(4, 200);
  const Matrix host = codegen::controller_commands(compiled, y);
  for (const auto& [target, tool] : {std::pair{codegen::PilTarget::atmega2560, "simavr"},
                                     std::pair{codegen::PilTarget::cortex_m7, "qemu-system-arm"}}) {
    if (!codegen::program_available(tool)) {
      std::cout << tool << " not installed: " << codegen::to_string(target) << " skipped\n";
      continue;
    }
    const codegen::PilRun run = codegen::processor_in_the_loop(code, target, y);
    const double difference = (run.commands - host).cwiseAbs().maxCoeff();
    std::cout << codegen::to_string(target) << ": " << run.max_count << " per step (max), "
              << run.mean_count << " mean; flash " << run.flash_bytes << " B, RAM " << run.ram_bytes
              << " B; max |u - u_host| = " << difference << "\n";
    EXPECT_EQ(difference, 0.0) << codegen::to_string(target) << ": IEEE float32 on both";
  }
}

}  // namespace
}  // namespace quell
