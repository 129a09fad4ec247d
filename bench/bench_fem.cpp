// Benchmarks of the fem and modal modules: a pose change and the lowest modes of a 3D arm
// and of quell's own 5-DOF arm (issue 20), its modes tracked over q3, assembly (about 1e4, 1e5,
// 1e6 DOFs, 1 and 2 threads; the lattice at 1e6) and the lowest 30 modes (sparse shift-invert
// Lanczos, 1e4 and 1e5 DOFs) of the 3D frames of grillage.hpp — a square grillage of m × m nodes
// 1 m apart in the x–y plane, steel tube links meshed into e elements each, clamped at the four
// corners.
// Peak memory of one assembly: /usr/bin/time -v build/release/bench/bench_fem
//   --benchmark_filter='BM_Assemble3dFrame/1000000/2' (minus the ~0.1 GB of the parsed structure).
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <map>
#include <vector>

#include "grillage.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_assurance.hpp"
#include "quell/modal/mode_classification.hpp"
#include "quell/modal/mode_tracking.hpp"
#include "quell_test/example_paths.hpp"

namespace {

using quell::bench::grillage_size;
using quell::bench::grillage_yaml;

const quell::fem::FeModel& grillage(long dofs) {
  static std::map<long, quell::fem::FeModel> models;
  if (!models.contains(dofs)) {
    const auto [m, e] = grillage_size(dofs);
    models.emplace(dofs, quell::fem::assemble(quell::fem::parse_structure(grillage_yaml(m, e))));
  }
  return models.at(dofs);
}

// Times the assembly of the frame grillage_yaml(m, e) with state.range(1) threads; the structure
// file is parsed once, outside the timing.
void time_assembly(benchmark::State& state, int m, int e) {
  const quell::fem::Structure s = quell::fem::parse_structure(grillage_yaml(m, e));
  Eigen::Index dofs = 0;
  for (auto _ : state) {
    const quell::fem::FeModel fe = quell::fem::assemble(s, {.threads = int(state.range(1))});
    dofs = fe.dofs.size();
  }
  state.counters["dofs"] = double(dofs);
}

// Arguments: about `dofs`, threads.
void BM_Assemble3dFrame(benchmark::State& state) {
  const auto [m, e] = grillage_size(state.range(0));
  time_assembly(state, m, e);
}
BENCHMARK(BM_Assemble3dFrame)
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The lattice of about 1e6 DOFs (71 × 71 nodes, 18 elements per link): many junctions, a larger
// kinematic problem for the rigid-body modes.
void BM_AssembleLattice(benchmark::State& state) {
  const auto [m, e] = quell::bench::lattice_size(state.range(0));
  time_assembly(state, m, e);
}
BENCHMARK(BM_AssembleLattice)->Args({1000000, 2})->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Lowest30Modes3dFrame(benchmark::State& state) {
  const quell::fem::FeModel& fe = grillage(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::modal_analysis(fe, {.modes = 30, .method = quell::EigenMethod::sparse}));
  state.counters["dofs"] = double(fe.dofs.size());
}
BENCHMARK(BM_Lowest30Modes3dFrame)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// Mode tracking between two poses: MAC of range(0) modes on 3000 DOFs against the same modes in
// reverse order, slightly perturbed, and their pairing.
void BM_MacAndPairing(benchmark::State& state) {
  const Eigen::Index modes = state.range(0);
  const quell::Matrix a = quell::Matrix::Random(3000, modes);
  const quell::Matrix b = a.rowwise().reverse() + 0.01 * quell::Matrix::Random(3000, modes);
  for (auto _ : state) benchmark::DoNotOptimize(quell::pair_modes(quell::modal_assurance(a, b)));
}
BENCHMARK(BM_MacAndPairing)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);

// A 3D arm of the 5-DOF kind (issue 20) with `elements` elements per link: a base column (yaw
// q1), a boom pitched by q3 and an arm extended by the prismatic q4 (a stretching link here),
// with a torsional spring at the pitch hinge; steel tubes, the column clamped.
std::string arm_yaml(int elements) {
  return fmt::format(R"(
dimension: 3d
materials: {{steel: {{E: 2.0e11, rho: 7850}}}}
sections: {{tube: {{shape: tube, diameter: 0.08, thickness: 0.005}}}}
joint_variables:
  q1: {{type: revolute, origin: [0, 0, 0.8], axis: [0, 0, 1], range: [-180deg, 180deg]}}
  q3: {{type: revolute, parent: q1, origin: [0, 0, 0.4], axis: [0, 1, 0], range: [-60deg, 60deg],
       joint: pitch}}
  q4: {{type: prismatic, parent: q3, origin: [1.2, 0, 0], axis: [1, 0, 0], range: [0, 0.8]}}
nodes:
  base: [0, 0, 0]
  yaw: {{frame: q1, at: [0, 0, 0]}}
  shoulder: {{frame: q1, at: [0, 0, 0.4]}}
  elbow: {{frame: q3, at: [1.2, 0, 0]}}
  tip: {{frame: q4, at: [0.6, 0, 0]}}
links:
  column: {{from: base, to: yaw, material: steel, section: tube, elements: {0}}}
  riser: {{from: yaw, to: shoulder, material: steel, section: tube, elements: {0}}}
  boom: {{from: shoulder, to: elbow, material: steel, section: tube, elements: {0}}}
  arm: {{from: elbow, to: tip, material: steel, section: tube, elements: {0}}}
joints:
  pitch: {{type: revolute, node: shoulder, release: [boom], stiffness: 5.0e4}}
supports: {{base: fixed}}
masses:
  - {{at: tip, mass: 5}}
)",
                     elements);
}

// A pose change and the lowest 10 modes of the arm (about state.range(0) DOFs): the structure
// placed at a new pose, assembled and solved (sparse shift-invert Lanczos above 1500 DOFs); the
// file is parsed once, outside the timing.
void BM_PoseChangeAndModes(benchmark::State& state) {
  const int elements = int(state.range(0) / 24);  // 4 links × 6 DOFs per node
  const quell::fem::Structure s = quell::fem::parse_structure(arm_yaml(elements));
  quell::fem::Pose pose;
  Eigen::Index dofs = 0;
  int k = 0;
  for (auto _ : state) {
    pose.values["q3"] = 0.1 * (k % 5);
    pose.values["q4"] = 0.1 * (k++ % 7);
    const quell::fem::FeModel fe = quell::fem::assemble(quell::fem::structure_at_pose(s, pose));
    benchmark::DoNotOptimize(quell::modal_analysis(fe, {.modes = 10}));
    dofs = fe.dofs.size();
  }
  state.counters["dofs"] = double(dofs);
}
BENCHMARK(BM_PoseChangeAndModes)->Arg(3000)->Arg(10000)->Unit(benchmark::kMillisecond);

// quell's own 5-DOF arm (examples/five_dof_arm/arm.yaml, its telescope a prismatic joint whose
// bearing stations move with q4): a pose change of q3 and q4, the assembly, the lowest 10 modes
// and their kinds. Run with QUELL_SOURCE_DIR set or from the repository root.
void BM_FiveDofArmPoseChangeAndModes(benchmark::State& state) {
  const quell::fem::Structure s =
      quell::fem::read_structure(quell::testing::example("five_dof_arm/arm.yaml"));
  quell::fem::Pose pose;
  Eigen::Index dofs = 0;
  int k = 0;
  for (auto _ : state) {
    pose.values["q3"] = 0.1 * (k % 5 - 2);
    pose.values["q4"] = 0.1 * (k++ % 7 - 4);
    const quell::fem::FeModel fe = quell::fem::assemble(quell::fem::structure_at_pose(s, pose));
    const quell::ModalSolution modes = quell::modal_analysis(fe, {.modes = 10});
    benchmark::DoNotOptimize(quell::classify_modes(fe, modes));
    dofs = fe.dofs.size();
  }
  state.counters["dofs"] = double(dofs);
}
BENCHMARK(BM_FiveDofArmPoseChangeAndModes)->Unit(benchmark::kMillisecond);

// The 5-DOF arm's lowest 10 modes tracked by MAC over q3 = −30…30°: in steps of 15° (Arg 15),
// halved automatically where a pairing is ambiguous, against steps of 5° (Arg 5, none halved).
void BM_FiveDofArmTrackingOverQ3(benchmark::State& state) {
  const quell::fem::Structure s =
      quell::fem::read_structure(quell::testing::example("five_dof_arm/arm.yaml"));
  const std::vector<quell::fem::Pose> poses =
      quell::fem::parse_pose_sweep(s, fmt::format("q3=-30:{}:30deg", state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(quell::track_modes(s, poses, {.modes = 10}));
}
BENCHMARK(BM_FiveDofArmTrackingOverQ3)->Arg(15)->Arg(5)->Unit(benchmark::kMillisecond);

}  // namespace
