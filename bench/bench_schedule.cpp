// Google Benchmark of gain scheduling over two variables (docs/schedule.md "Several variables"):
// examples/three_link (the 2L2JM with a third link) over q2 × q3 = {0, 15, 30°} × {0, 15°}, 7
// modes (3 rigid): the aligned modal plants on the 6 grid points (one basis over the grid, the
// edge off the spanning tree checked) and their LQG designs; the scheduled controller at the
// centre of a cell (the bilinear interpolation of 4 corners and the observer); and the frozen
// loops at and between the points (15: the grid refined by 1 value in each direction); the C99
// of the schedule at 1 kHz (emit_scheduled_c99: tables of 6 point controllers and the
// interpolation) and its frozen-time float32 bound on the grid refined by 3.
// Run with QUELL_SOURCE_DIR set or from the repository root (quell_test/example_paths.hpp).
#include <benchmark/benchmark.h>

#include <numbers>

#include "quell/codegen/scheduled_c99_emitter.hpp"
#include "quell/codegen/scheduled_float32_bound.hpp"
#include "quell/fem/structure.hpp"
#include "quell/schedule/aligned_modal_plants.hpp"
#include "quell/schedule/discrete_schedule.hpp"
#include "quell/schedule/frozen_pose_stability.hpp"
#include "quell/schedule/schedule_lqg.hpp"
#include "quell/schedule/scheduled_controller.hpp"
#include "quell_test/example_paths.hpp"

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

struct ThreeLinkSchedule {
  quell::fem::Structure structure =
      quell::fem::read_structure(quell::testing::example("three_link/structure.yaml"));
  std::vector<quell::InputSpec> inputs{
      quell::parse_input_spec("tau1=joint1:rz"),
      quell::parse_input_spec("tau2=torque(link2@0:rz,joint2:rz)"),
      quell::parse_input_spec("tau3=torque(link3@0:rz,joint3:rz)")};
  std::vector<quell::OutputSpec> outputs{
      quell::parse_output_spec("tip:uy"), quell::parse_output_spec("joint1:rz"),
      quell::parse_output_spec("link2@0:rz"), quell::parse_output_spec("link3@0:rz")};
  quell::ModalDamping damping = quell::ModalDamping::uniform(0.005);
  quell::ScheduleGrid grid{{"q2", "q3"}, {{0.0, 15 * kDegree, 30 * kDegree}, {0.0, 15 * kDegree}}};

  quell::ScheduledController design() const {
    std::vector<quell::StateSpace> plants;
    for (quell::AlignedModalPlant& p :
         quell::aligned_modal_plants(structure, grid, {}, inputs, outputs, damping, {.modes = 7}))
      plants.push_back(std::move(p.sys));
    return quell::schedule_lqg(grid, plants,
                               {.Qy = quell::Vector::Constant(4, 1e4).asDiagonal(),
                                .R = quell::Matrix::Identity(3, 3),
                                .Qn = quell::Matrix::Identity(3, 3),
                                .Rn = 1e-6 * quell::Matrix::Identity(4, 4)});
  }
  quell::StateSpace plant_at(const std::vector<double>& q) const {
    return quell::aligned_modal_plants(structure, {quell::fem::Pose{{{"q2", q[0]}, {"q3", q[1]}}}},
                                       inputs, outputs, damping, {.modes = 7})
        .front()
        .sys;
  }
};

void BM_ScheduleDesignTwoVariables(benchmark::State& state) {
  const ThreeLinkSchedule arm;
  for (auto _ : state) benchmark::DoNotOptimize(arm.design());
}
BENCHMARK(BM_ScheduleDesignTwoVariables)->Unit(benchmark::kMillisecond)->UseRealTime();

// At q2 = 22.5°, q3 = 7.5°: the centre of the cell [15°, 30°] × [0, 15°].
void BM_ScheduledControllerAtTwoVariables(benchmark::State& state) {
  const quell::ScheduledController schedule = ThreeLinkSchedule().design();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::scheduled_controller_at(schedule, {22.5 * kDegree, 7.5 * kDegree}));
}
BENCHMARK(BM_ScheduledControllerAtTwoVariables)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_FrozenLoopsTwoVariables(benchmark::State& state) {
  const ThreeLinkSchedule arm;
  const quell::ScheduledController schedule = arm.design();
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::frozen_pose_stability(
        schedule, [&](const std::vector<double>& q) { return arm.plant_at(q); }, 1));
}
BENCHMARK(BM_FrozenLoopsTwoVariables)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ScheduledC99Emitter(benchmark::State& state) {
  const quell::DiscreteSchedule d = quell::discretize_schedule(ThreeLinkSchedule().design(), 1e-3);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::codegen::emit_scheduled_c99(d, {.prefix = "sched"}));
}
BENCHMARK(BM_ScheduledC99Emitter)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ScheduledFloat32Bound(benchmark::State& state) {
  const quell::DiscreteSchedule d = quell::discretize_schedule(ThreeLinkSchedule().design(), 1e-3);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::codegen::scheduled_float32_error_bound(d, 3, 1000));
}
BENCHMARK(BM_ScheduledFloat32Bound)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
