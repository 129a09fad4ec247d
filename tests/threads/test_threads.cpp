// Thread-safety stress test of the library (docs/architecture.md, "Threads"): N threads run
// different algorithms at once — care (SLICOT SB02OD), hinfsyn (SB10FD, serialized), modal
// analysis of an assembled structure (read from YAML), welch (FFTW, planning serialized), lsim
// and reading a model file (JSON) — and every result must equal, bit for bit, the one computed
// on a single thread. A second set runs the modules added since: mussv (AB13MD), a short musyn
// (SB10FD and SB10YD's D fits), n4sid of two experiments (IB01AD's sequential batches, whose
// sample count is SAVE'd) and ERA, vector fitting, modal analysis of the 5-DOF arm at a pose,
// a sweep point (a whole study) and a scheduled LQG over the 2L2JM's poses. Run under
// ThreadSanitizer with `make tsan`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "identification/three_modes.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/identification/era.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/identification/vector_fitting.hpp"
#include "quell/io/model_file.hpp"
#include "quell/linalg/riccati.hpp"
#include "quell/lti/d2c.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_damping.hpp"
#include "quell/modal/plant_spec.hpp"
#include "quell/robust/mussv.hpp"
#include "quell/robust/musyn.hpp"
#include "quell/schedule/aligned_modal_plants.hpp"
#include "quell/schedule/schedule_lqg.hpp"
#include "quell/signal/welch.hpp"
#include "quell/simulation/time_response.hpp"
#include "quell/sweep/run_sweep.hpp"
#include "quell/sweep/sweep_grid.hpp"
#include "quell_test/sweep_case.hpp"
#include "robust/robust_performance_chain.hpp"

namespace quell {
namespace {

// 4 threads × 3 rounds of the 6 tasks: each task runs 12 times concurrently with the others,
// enough for ThreadSanitizer to see every pair of tasks overlap on 2 cores.
constexpr int kThreads = 4;
constexpr int kRounds = 3;
constexpr double kDegree = std::numbers::pi / 180.0;

std::filesystem::path example(const char* relative) {
  const char* source = std::getenv("QUELL_SOURCE_DIR");
  return std::filesystem::path(source != nullptr ? source : QUELL_SOURCE_DIR) / "examples" /
         relative;
}

// Every task returns its result as one matrix (several results stacked column-wise).
using Task = std::function<Matrix()>;

Matrix stack(const std::vector<Matrix>& parts) {
  Eigen::Index rows = 0, cols = 0;
  for (const Matrix& p : parts) {
    rows = std::max(rows, p.rows());
    cols += p.cols();
  }
  Matrix out = Matrix::Zero(rows, cols);
  Eigen::Index at = 0;
  for (const Matrix& p : parts) {
    out.block(0, at, p.rows(), p.cols()) = p;
    at += p.cols();
  }
  return out;
}

// A lightly damped 4-state plant (two modes), its LQR Riccati solution.
Matrix care_task() {
  Matrix A(4, 4), B(4, 1);
  A << 0, 1, 0, 0, -4, -0.04, 1, 0, 0, 0, 0, 1, 2, 0, -25, -0.1;
  B << 0, 1, 0, 0.5;
  const RiccatiSolution s = care(A, B, Matrix::Identity(4, 4), Matrix::Identity(1, 1));
  return stack({s.X, s.K.transpose()});
}

// An H∞ synthesis on the unstable two-state plant of tests/control (3 disturbances, so the
// SB10FD wrapper pads the measurements).
Matrix hinfsyn_task() {
  Matrix A(2, 2), B(2, 4), C(4, 2), D = Matrix::Zero(4, 4);
  A << 1.0, 0.0, 0.0, -2.0;
  B << 1, 0, 0, 1, 0, 1, 0, 1;
  C << 1, 0, 0, 1, 0, 0, 1, 1;
  D(2, 3) = 1.0;
  D(3, 2) = 1.0;
  const HinfResult r = hinfsyn(StateSpace(A, B, C, D), 1, 1);
  return stack({r.K.A(), r.K.B(), r.K.C().transpose(), r.K.D(), Matrix::Constant(1, 1, r.gamma)});
}

// The cantilever of examples/cantilever: structure file, FE assembly, the 8 lowest modes.
Matrix modal_task() {
  const fem::FeModel fe = fem::assemble(fem::read_structure(example("cantilever/structure.yaml")));
  const ModalSolution s = modal_analysis(fe, {.modes = 8, .method = EigenMethod::sparse});
  return stack({s.omega, s.Z});
}

// Welch PSD of a deterministic two-tone signal with a pseudo-random (LCG) component.
Matrix welch_task() {
  constexpr Eigen::Index n = 8192;
  Vector x(n);
  std::uint64_t state = 12345;
  for (Eigen::Index i = 0; i < n; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double noise = double(state >> 11) / double(1ULL << 53) - 0.5;
    x(i) = std::sin(0.1 * double(i)) + 0.3 * std::sin(0.77 * double(i)) + noise;
  }
  const Spectrum s = welch(x, {.fs = 100.0, .nperseg = 512});
  return stack({s.f, s.psd});
}

// lsim of the model file examples/cantilever/cantilever.json (read concurrently too) under a
// chirp at its first input.
Matrix lsim_task() {
  const StateSpace sys = read_model(example("cantilever/cantilever.json"));
  constexpr Eigen::Index n = 2000;
  const Vector t = Vector::LinSpaced(n, 0.0, 0.999);
  Matrix u = Matrix::Zero(n, sys.B().cols());
  for (Eigen::Index i = 0; i < n; ++i) u(i, 0) = std::sin(20.0 * t(i) * t(i));
  return lsim(sys, u, t).y;
}

Matrix read_model_task() {
  const StateSpace sys = read_model(example("cantilever/cantilever.json"));
  return stack({sys.A(), sys.B(), sys.C().transpose(), sys.D().transpose()});
}

// A complex matrix as [Re Im].
Matrix real_parts(const ComplexMatrix& M) { return stack({M.real(), M.imag()}); }

// μ of a seeded 4×4 complex matrix with two real repeated scalars and a full 2×2 block (the
// D–G upper bound, AB13MD's structure, and the power-iteration lower bound with its Δ).
Matrix mussv_task() {
  ComplexMatrix M(4, 4);
  std::uint64_t state = 2024;
  for (Eigen::Index k = 0; k < M.size(); ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    M(k) = Complex(double(state >> 40) / double(1ULL << 24) - 0.5, double(k % 5) / 4.0 - 0.5);
  }
  const MussvResult r = mussv(M, parse_block_structure("-1,0;-1,0;2,2"));
  return stack(
      {Matrix::Constant(1, 1, r.upper), Matrix::Constant(1, 1, r.lower), real_parts(r.Delta)});
}

// Two D–K iterations on the chain of tests/robust with two uncertain real parameters and a
// performance block, on 40 frequencies: hinfsyn (SB10FD) and the D-scale fits (SB10YD).
Matrix musyn_task() {
  const MusynResult r = musyn(
      testing::robust_performance_chain(), parse_block_structure(testing::kRobustPerformanceBlocks),
      1, 1, {.frequencies = Vector::LinSpaced(40, 0.01, 100.0), .max_iterations = 2});
  return stack({r.K.A(), r.K.B(), r.K.C().transpose(), r.mu_upper});
}

// N4SID of two experiments of the seeded three-mode system (IB01AD's first and last batch,
// then IB01BD) and ERA of its Markov parameters.
Matrix identification_task() {
  const testing::ThreeModes modes;
  Matrix u1, u2;
  const SimulationResult y1 = modes.record(600, u1, 11), y2 = modes.record(500, u2, 12);
  const std::vector<Matrix> u{u1, u2}, y{y1.y, y2.y};
  const IdentifiedModel n4 = n4sid(u, y, testing::ThreeModes::Ts, {.order = 6});
  std::vector<Matrix> markov{modes.model.D()};
  Matrix power = Matrix::Identity(6, 6);
  for (int k = 1; k < 60; ++k) {
    markov.push_back(modes.model.C() * power * modes.model.B());
    power = modes.model.A() * power;
  }
  const EraResult e = era(markov, testing::ThreeModes::Ts, {.order = 6});
  return stack(
      {n4.model.A(), n4.model.C().transpose(), n4.singular_values, e.model.A(), e.singular_values});
}

// Vector fitting (6 poles) of the continuous three-mode system's response at 120 frequencies.
Matrix vector_fitting_task() {
  const testing::ThreeModes modes;
  const StateSpace continuous = d2c(modes.model);
  const Vector w = Vector::LinSpaced(120, 1.0, 120.0);
  const VectorFittingResult r = vector_fitting(w, freqresp(continuous, w).response, {.order = 6});
  return stack({r.model.A(), r.model.C().transpose(), real_parts(r.poles)});
}

// The 5-DOF arm of examples/five_dof_arm at q2 = 20°, q4 = 0.1 m (structure_at_pose, the joint
// frames' forward kinematics), assembled, its 10 lowest modes.
Matrix arm_pose_task() {
  const fem::Structure arm = fem::read_structure(example("five_dof_arm/arm.yaml"));
  const fem::FeModel fe =
      fem::assemble(fem::structure_at_pose(arm, fem::parse_pose(arm, "q2=20deg,q4=0.1")));
  const ModalSolution s = modal_analysis(fe, {.modes = 10, .method = EigenMethod::sparse});
  return stack({s.omega, s.Z});
}

// Point 1 of a sweep of the small case of tests/support (a whole study: model, reduction, H∞
// design, disturbance response), its record without the wall time.
Matrix sweep_point_task() {
  const sweep::SweepGrid grid =
      sweep::cartesian_grid({sweep::parse_sweep_variable("model.zeta=0.01,0.03")});
  const sweep::PointRecord r = sweep::run_point(testing::small_case(), grid, 1);
  const auto column = [](const std::vector<double>& v) -> Matrix {
    return Eigen::Map<const Vector>(v.data(), Eigen::Index(v.size()));
  };
  std::vector<Matrix> parts{column(r.swept)};
  for (const auto& scalar : r.scalars) parts.push_back(Matrix::Constant(1, 1, scalar.value_or(-1)));
  for (const auto& array : r.arrays) parts.push_back(column(array));
  return stack(parts);
}

// The scheduled LQG of the 2L2JM (examples/two_link) over q2 = 0°, 30°, 60°: the aligned modal
// plants at each pose, one LQG design per pose.
Matrix schedule_task() {
  const fem::Structure structure = fem::read_structure(example("two_link/structure.yaml"));
  std::vector<fem::Pose> poses;
  for (const double degrees : {0.0, 30.0, 60.0}) poses.push_back({{{"q2", degrees * kDegree}}});
  const std::vector<AlignedModalPlant> aligned = aligned_modal_plants(
      structure, poses,
      {parse_input_spec("tau1=joint1:rz"), parse_input_spec("tau2=torque(link2@0:rz,joint2:rz)")},
      {parse_output_spec("tip:uy"), parse_output_spec("joint1:rz"),
       parse_output_spec("link2@0:rz")},
      ModalDamping::uniform(0.005), {.modes = 6});
  std::vector<double> grid;
  std::vector<StateSpace> plants;
  for (const AlignedModalPlant& p : aligned) {
    grid.push_back(p.pose.values.at("q2"));
    plants.push_back(p.sys);
  }
  const ScheduledController c = schedule_lqg("q2", grid, plants,
                                             {.Qy = Vector::Constant(3, 1e4).asDiagonal(),
                                              .R = Matrix::Identity(2, 2),
                                              .Qn = Matrix::Identity(2, 2),
                                              .Rn = 1e-6 * Matrix::Identity(3, 3)});
  std::vector<Matrix> parts;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    parts.push_back(c.K[i].transpose());
    parts.push_back(c.L[i]);
  }
  return stack(parts);
}

// Runs every task kRounds times on each of kThreads threads at once (each thread starting at
// another task) and expects each result to equal, bit for bit, its single-threaded value
// (computed first, on this thread): the algorithms are deterministic and share no mutable
// state between calls, or serialize what they share.
void expect_concurrent_results_equal_serial(
    const std::vector<std::pair<std::string, Task>>& tasks) {
  std::vector<Matrix> reference;
  for (const auto& [name, task] : tasks) reference.push_back(task());

  const std::size_t n_tasks = tasks.size();
  // results[thread][round * n_tasks + task]; each thread starts at a different task.
  std::vector<std::vector<Matrix>> results(kThreads);
  std::vector<std::vector<std::string>> errors(kThreads);
  {
    std::vector<std::jthread> threads;
    for (int w = 0; w < kThreads; ++w)
      threads.emplace_back([&, w] {
        results[w].resize(kRounds * n_tasks);
        for (int r = 0; r < kRounds; ++r)
          for (std::size_t k = 0; k < n_tasks; ++k) {
            const std::size_t task = (k + std::size_t(w)) % n_tasks;
            try {
              results[w][r * n_tasks + task] = tasks[task].second();
            } catch (const std::exception& e) {
              errors[w].push_back(tasks[task].first + ": " + e.what());
            }
          }
      });
  }
  for (int w = 0; w < kThreads; ++w) {
    for (const std::string& e : errors[w]) ADD_FAILURE() << "thread " << w << ": " << e;
    for (int r = 0; r < kRounds; ++r)
      for (std::size_t task = 0; task < n_tasks; ++task) {
        const Matrix& got = results[w][r * n_tasks + task];
        const Matrix& want = reference[task];
        EXPECT_TRUE(got.rows() == want.rows() && got.cols() == want.cols() && got == want)
            << tasks[task].first << " on thread " << w << ", round " << r
            << " differs from its single-threaded result";
      }
  }
}

TEST(Threads, ConcurrentAlgorithmsGiveTheirSingleThreadedResults) {
  expect_concurrent_results_equal_serial({{"care", care_task},
                                          {"hinfsyn", hinfsyn_task},
                                          {"modal_analysis", modal_task},
                                          {"welch", welch_task},
                                          {"lsim", lsim_task},
                                          {"read_model", read_model_task}});
}

// The modules added since (robust, identification, poses, sweep, schedule), together.
TEST(Threads, ConcurrentNewModulesGiveTheirSingleThreadedResults) {
  expect_concurrent_results_equal_serial({{"mussv", mussv_task},
                                          {"musyn", musyn_task},
                                          {"n4sid_era", identification_task},
                                          {"vector_fitting", vector_fitting_task},
                                          {"arm_at_pose", arm_pose_task},
                                          {"sweep_point", sweep_point_task},
                                          {"schedule_lqg", schedule_task}});
}

}  // namespace
}  // namespace quell
