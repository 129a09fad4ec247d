// The moving arm's closed loop (docs/schedule.md "The moving arm"). Oracles: the minimum-jerk
// profile's closed form at its ends and middle; at a frozen pose (a move from θ to θ) the LPV
// run equals lsim of the closed loop (the exact zero-order-hold discretization: a second method,
// within RK4's O(dt⁴) error); along a move of q2 from 0 to 90° in 1.5 s under a seeded force,
// the 2L2JM's loop with the scheduled controller against the one designed at the start (tip RMS,
// peak torques).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quell/control/lqg.hpp"
#include "quell/fem/structure.hpp"
#include "quell/schedule/aligned_modal_plants.hpp"
#include "quell/schedule/moving_loop.hpp"
#include "quell/schedule/schedule_lqg.hpp"
#include "quell/simulation/time_response.hpp"
#include "quell/vibration/excitation.hpp"
#include "quell_test/example_paths.hpp"

namespace quell {
namespace {

constexpr double kOneDegree = std::numbers::pi / 180.0;

TEST(JointPosition, IsTheMinimumJerkProfile) {
  const JointMove move{.from = 1.0, .to = 3.0, .duration = 2.0};
  EXPECT_EQ(joint_position(move, -1.0), 1.0);
  EXPECT_EQ(joint_position(move, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(joint_position(move, 1.0), 2.0);  // τ = 1/2: 10/8 − 15/16 + 6/32 = 1/2
  EXPECT_DOUBLE_EQ(joint_position(move, 0.5), 1.0 + 2.0 * (10.0 / 64 - 15.0 / 256 + 6.0 / 1024));
  EXPECT_EQ(joint_position(move, 2.0), 3.0);
  EXPECT_EQ(joint_position(move, 5.0), 3.0);
}

// The 2L2JM with joint torques, the disturbance force at L/6 of link 1, the tip and both links'
// rotations measured; 6 modes, ζ = 0.5%.
struct MovingTwoLink {
  fem::Structure structure = fem::read_structure(testing::example("two_link/structure.yaml"));
  std::vector<InputSpec> controls{parse_input_spec("tau1=joint1:rz"),
                                  parse_input_spec("tau2=torque(link2@0:rz,joint2:rz)")};
  std::vector<OutputSpec> outputs{parse_output_spec("tip:uy"), parse_output_spec("joint1:rz"),
                                  parse_output_spec("link2@0:rz")};

  std::vector<AlignedModalPlant> plants(const std::vector<double>& degrees,
                                        bool disturbance) const {
    std::vector<fem::Pose> poses;
    for (const double d : degrees) poses.push_back({{{"q2", d * kOneDegree}}});
    std::vector<InputSpec> inputs = controls;
    if (disturbance) inputs.push_back(parse_input_spec("d=disturbance:uy:disturbance"));
    return aligned_modal_plants(structure, poses, inputs, outputs, ModalDamping::uniform(0.005),
                                {.modes = 6});
  }
};

ScheduledController design(const MovingTwoLink& arm, const std::vector<double>& degrees) {
  std::vector<double> grid;
  std::vector<StateSpace> plants;
  for (AlignedModalPlant& p : arm.plants(degrees, false)) {
    grid.push_back(p.pose.values.at("q2"));
    plants.push_back(std::move(p.sys));
  }
  return schedule_lqg("q2", grid, plants,
                      {.Qy = Vector::Constant(3, 1e4).asDiagonal(),
                       .R = Matrix::Identity(2, 2),
                       .Qn = Matrix::Identity(2, 2),
                       .Rn = 1e-6 * Matrix::Identity(3, 3)});
}

// A seeded uniform force in [−1, 1) N (quell::uniform_noise), each value held 10 ms, on the grid of
// dt = 0.1 ms.
Matrix held_force(Eigen::Index samples) {
  const TimeSeries values =
      uniform_noise(1.0, {.fs = 100.0, .duration = double(samples) / 1e4}, 2026);
  Matrix d(samples, 1);
  for (Eigen::Index k = 0; k < samples; ++k) d(k, 0) = values.values()(k / 100, 0);
  return d;
}

TEST(MovingLoop, AtAFrozenPoseIsTheLtiClosedLoop) {
  const MovingTwoLink arm;
  const ScheduledController c = design(arm, {30});
  const StateSpace plant = arm.plants({30}, true).front().sys;
  const StateSpace controller = scheduled_controller_at(c, 30 * kOneDegree);
  constexpr double dt = 1e-4;
  const Matrix d = held_force(5000);
  const MovingLoop moving = simulate_moving_loop(
      {30 * kOneDegree}, {plant}, 2, [&](double) { return controller; },
      {.from = 30 * kOneDegree, .to = 30 * kOneDegree, .duration = 1.0}, d, dt);
  ASSERT_FALSE(moving.diverged);
  const ClosedLoop loop = close_loop(plant, controller, {0, 1}, {0, 1, 2});
  Matrix u = Matrix::Zero(d.rows(), 3);
  u.col(2) = d.col(0);
  const SimulationResult exact = lsim(loop.sys, u, moving.t);
  // RK4's global error is O(dt⁴): at ω·dt ≤ 0.084 (the 6th mode, 134 Hz, dt = 0.1 ms) measured
  // 1.1e-7 of the peak; lsim's zero-order hold is exact for the held d
  constexpr double kRungeKutta = 1e-6;
  const double scale = exact.y.col(0).cwiseAbs().maxCoeff();
  EXPECT_LT((moving.y.col(0) - exact.y.col(0)).cwiseAbs().maxCoeff(), kRungeKutta * scale);
}

TEST(MovingLoop, TheScheduledControllerBeatsTheDesignAtTheStartAlongTheMove) {
  const MovingTwoLink arm;
  const std::vector<double> degrees{0, 30, 60, 90};
  const ScheduledController scheduled = design(arm, degrees);
  std::vector<double> grid;
  std::vector<StateSpace> plants;
  for (AlignedModalPlant& p : arm.plants({0, 10, 20, 30, 40, 50, 60, 70, 80, 90}, true)) {
    grid.push_back(p.pose.values.at("q2"));
    plants.push_back(std::move(p.sys));
  }
  constexpr double dt = 1e-4;
  const Matrix d = held_force(20000);
  const JointMove move{.from = 0.0, .to = 90 * kOneDegree, .duration = 1.5};
  const MovingLoop with_schedule = simulate_moving_loop(
      grid, plants, 2, [&](double q2) { return scheduled_controller_at(scheduled, q2); }, move, d,
      dt);
  const StateSpace at_a = scheduled_controller_at(scheduled, 0.0);
  const MovingLoop fixed = simulate_moving_loop(
      grid, plants, 2, [&](double) { return at_a; }, move, d, dt);
  EXPECT_FALSE(with_schedule.diverged);
  EXPECT_FALSE(fixed.diverged);
  // measured (seeded, deterministic): tip RMS 0.178 mm scheduled against 0.263 mm with the design
  // at A; peak torques 0.069 and 0.061 N·m against 0.33 and 0.24 N·m
  EXPECT_LT(with_schedule.rms(0), fixed.rms(0));
  EXPECT_LT(with_schedule.peak_u(0), fixed.peak_u(0));
  EXPECT_LT(with_schedule.peak_u(1), fixed.peak_u(1));
  RecordProperty("tip_rms_scheduled_m", std::to_string(with_schedule.rms(0)));
  RecordProperty("tip_rms_fixed_m", std::to_string(fixed.rms(0)));
}

}  // namespace
}  // namespace quell
