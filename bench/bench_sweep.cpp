// Google Benchmark of the sweep module (docs/sweep.md): points per second of a small sweep (the
// cantilever case of quell_test/sweep_case.hpp, 8 points) on 1 and 2 threads, and the result
// store's overhead per point — one transaction in SQLite's write-ahead log, synchronous NORMAL
// (quell/sweep/result_store.hpp), on the file system of the temporary directory — against the
// point's study time. Issue 21's pose sweeps and gain scheduling: a point of the 2L2JM swept over
// its pose variable q2 (its structure placed at the pose, 8 modes tracked by MAC from the first
// point: 19 modal analyses at 90°), the schedule's LQG designs at 4 poses on the aligned modal
// basis, the scheduled controller at a pose between two designs (the interpolation), and the
// moving arm's closed loop (q2 from 0 to 90° in 1.5 s, 2 s at 0.1 ms: the controller rebuilt at
// 3 poses per step). The store's outputs (issue 21's report and exports) on 32 records (an 8 × 4
// grid over model.zeta and controller.r, each the record of the small case's study, scaled): the
// CSV and HDF5 exports, and the sweep report (its default quantities: 4 gnuplot heat maps, γ a
// warning for the LQG case, the modal map, results.json).
// Run with QUELL_SOURCE_DIR set or from the repository root (quell_test/example_paths.hpp).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <numbers>

#include "quell/fem/structure.hpp"
#include "quell/report/sweep_report.hpp"
#include "quell/schedule/aligned_modal_plants.hpp"
#include "quell/schedule/moving_loop.hpp"
#include "quell/schedule/schedule_lqg.hpp"
#include "quell/schedule/scheduled_controller.hpp"
#include "quell/sweep/csv_export.hpp"
#include "quell/sweep/hdf5_export.hpp"
#include "quell/sweep/result_store.hpp"
#include "quell/sweep/run_sweep.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/sweep_case.hpp"
#include "quell_test/temp_dir.hpp"

namespace {

using namespace quell::sweep;

SweepGrid bench_grid() {
  return cartesian_grid({parse_sweep_variable("model.zeta=0.01:0.01:0.04"),
                         parse_sweep_variable("controller.r=1,10")});
}

std::vector<std::int64_t> all_rows(const SweepGrid& grid) {
  std::vector<std::int64_t> points(std::size_t(grid.values.rows()));
  for (std::size_t k = 0; k < points.size(); ++k) points[k] = std::int64_t(k);
  return points;
}

// The 8 points of the grid on state.range(0) threads, records kept in memory.
void BM_SweepPoints(benchmark::State& state) {
  const SweepCase sweep_case = quell::testing::small_case();
  const SweepGrid grid = bench_grid();
  const std::vector<std::int64_t> points = all_rows(grid);
  for (auto _ : state) {
    std::size_t records = 0;
    run_sweep(sweep_case, grid, points, {.threads = int(state.range(0))},
              [&](PointRecord) { ++records; });
    benchmark::DoNotOptimize(records);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(points.size()));
}
BENCHMARK(BM_SweepPoints)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One point's record written to a store (one transaction), the record of the case's study.
void BM_StoreWritePoint(benchmark::State& state) {
  const SweepGrid grid = bench_grid();
  const PointRecord record = run_point(quell::testing::small_case(), grid, 0);
  const quell::testing::TempDir dir;
  ResultStore store = ResultStore::create(
      dir / "bench.db",
      {.case_hash = "0", .grid = grid.description, .variables = grid.paths, .points = 1 << 30});
  std::int64_t point = 0;
  for (auto _ : state) {
    PointRecord r = record;
    r.point = point++;
    store.write(r);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StoreWritePoint)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The 2L2JM's point at q2 = 90° of a sweep over q2=0:30:90deg: the modal study at the pose and the
// tracking of its 8 modes from 0°.
void BM_PoseSweepPoint(benchmark::State& state) {
  const SweepCase arm{.text = "model:\n  source: '" +
                              quell::testing::example("two_link/structure.yaml").string() +
                              "'\n  modes: 8\n  inputs: [tau=joint1:rz]\n  outputs: [tip:uy]\n",
                      .source = "arm.yaml"};
  const SweepGrid grid = cartesian_grid({parse_sweep_variable("q2=0:30:90deg")});
  for (auto _ : state) benchmark::DoNotOptimize(run_point(arm, grid, 3));
}
BENCHMARK(BM_PoseSweepPoint)->Unit(benchmark::kMillisecond)->UseRealTime();

// The 2L2JM's aligned modal plants (6 modes) at q2 = 0, 30, 60, 90° and one LQG design each.
struct TwoLinkSchedule {
  quell::fem::Structure structure =
      quell::fem::read_structure(quell::testing::example("two_link/structure.yaml"));
  std::vector<quell::InputSpec> inputs{
      quell::parse_input_spec("tau1=joint1:rz"),
      quell::parse_input_spec("tau2=torque(link2@0:rz,joint2:rz)")};
  std::vector<quell::OutputSpec> outputs{quell::parse_output_spec("tip:uy"),
                                         quell::parse_output_spec("joint1:rz"),
                                         quell::parse_output_spec("link2@0:rz")};

  quell::ScheduledController design() const {
    std::vector<quell::fem::Pose> poses;
    for (const double degrees : {0.0, 30.0, 60.0, 90.0})
      poses.push_back({{{"q2", degrees * std::numbers::pi / 180.0}}});
    std::vector<double> grid;
    std::vector<quell::StateSpace> plants;
    for (quell::AlignedModalPlant& p :
         quell::aligned_modal_plants(structure, poses, inputs, outputs,
                                     quell::ModalDamping::uniform(0.005), {.modes = 6})) {
      grid.push_back(p.pose.values.at("q2"));
      plants.push_back(std::move(p.sys));
    }
    return quell::schedule_lqg("q2", grid, plants,
                               {.Qy = quell::Vector::Constant(3, 1e4).asDiagonal(),
                                .R = quell::Matrix::Identity(2, 2),
                                .Qn = quell::Matrix::Identity(2, 2),
                                .Rn = 1e-6 * quell::Matrix::Identity(3, 3)});
  }
};

void BM_ScheduleDesign(benchmark::State& state) {
  const TwoLinkSchedule arm;
  for (auto _ : state) benchmark::DoNotOptimize(arm.design());
}
BENCHMARK(BM_ScheduleDesign)->Unit(benchmark::kMillisecond)->UseRealTime();

// The scheduled controller at q2 = 45° (between the designs at 30° and 60°).
void BM_ScheduledControllerAt(benchmark::State& state) {
  const quell::ScheduledController schedule = TwoLinkSchedule().design();
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::scheduled_controller_at(schedule, std::numbers::pi / 4));
}
BENCHMARK(BM_ScheduledControllerAt)->Unit(benchmark::kMicrosecond)->UseRealTime();

// 2 s of the moving 2L2JM (20000 RK4 steps) with the scheduled controller, a force of 1 N on
// link 1.
void BM_MovingLoop(benchmark::State& state) {
  const TwoLinkSchedule arm;
  const quell::ScheduledController schedule = arm.design();
  std::vector<quell::fem::Pose> poses;
  for (int degrees = 0; degrees <= 90; degrees += 10)
    poses.push_back({{{"q2", degrees * std::numbers::pi / 180.0}}});
  std::vector<quell::InputSpec> inputs = arm.inputs;
  inputs.push_back(quell::parse_input_spec("d=disturbance:uy:disturbance"));
  std::vector<double> grid;
  std::vector<quell::StateSpace> plants;
  for (quell::AlignedModalPlant& p :
       quell::aligned_modal_plants(arm.structure, poses, inputs, arm.outputs,
                                   quell::ModalDamping::uniform(0.005), {.modes = 6})) {
    grid.push_back(p.pose.values.at("q2"));
    plants.push_back(std::move(p.sys));
  }
  const quell::Matrix force = quell::Matrix::Ones(20000, 1);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::simulate_moving_loop(
        grid, plants, 2, [&](double q2) { return quell::scheduled_controller_at(schedule, q2); },
        {.from = 0.0, .to = std::numbers::pi / 2, .duration = 1.5}, force, 1e-4));
  state.SetItemsProcessed(state.iterations() * force.rows());
}
BENCHMARK(BM_MovingLoop)->Unit(benchmark::kMillisecond)->UseRealTime();

// The 32 points of an 8 × 4 grid with one study's record each (swept values set, the RMS scaled
// by the point so that the heat maps are not flat), and the store identity of that grid.
struct ThirtyTwoPoints {
  SweepGrid grid = cartesian_grid({parse_sweep_variable("model.zeta=0.01:0.01:0.08"),
                                   parse_sweep_variable("controller.r=1,10,100,1000")});
  StoreIdentity identity{.case_hash = "0",
                         .grid = grid.description,
                         .variables = grid.paths,
                         .points = grid.values.rows()};
  std::vector<PointRecord> records;

  ThirtyTwoPoints() {
    const PointRecord record = run_point(quell::testing::small_case(), grid, 0);
    for (Eigen::Index k = 0; k < grid.values.rows(); ++k) {
      PointRecord r = record;
      r.point = k;
      r.swept = {grid.values(k, 0), grid.values(k, 1)};
      for (auto& scalar : r.scalars)
        if (scalar) *scalar *= 1.0 + 0.01 * double(k);
      records.push_back(std::move(r));
    }
  }
};

void BM_ExportCsv32(benchmark::State& state) {
  const ThirtyTwoPoints p;
  for (auto _ : state) benchmark::DoNotOptimize(csv_table(p.identity.variables, p.records));
  state.SetItemsProcessed(state.iterations() * 32);
}
BENCHMARK(BM_ExportCsv32)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_ExportHdf532(benchmark::State& state) {
  const ThirtyTwoPoints p;
  const quell::testing::TempDir dir;
  for (auto _ : state) write_hdf5_export(dir / "bench.h5", p.identity, p.records);
  state.SetItemsProcessed(state.iterations() * 32);
}
BENCHMARK(BM_ExportHdf532)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SweepReport32(benchmark::State& state) {
  const ThirtyTwoPoints p;
  const quell::testing::TempDir dir;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::report::write_sweep_report(p.identity, p.records, {}, dir.path()));
  state.SetItemsProcessed(state.iterations() * 32);
}
BENCHMARK(BM_SweepReport32)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
