// Gain scheduling over a pose (issue 21): the aligned modal plants of the 2L2JM, the scheduled
// LQG controller and its frozen-pose stability. Oracles: a scalar schedule interpolated by hand
// (closed form), the point designs of lqg at the grid values (the schedule must be them exactly),
// the modal frequencies of each pose's own ascending analysis (an aligned plant is the same
// plant in another basis: the same poles), the continuity of the aligned input/output rows
// (no sign flip between 5° steps), and the poles of every frozen closed loop.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/control/lqg.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/schedule/aligned_modal_plants.hpp"
#include "quell/schedule/frozen_pose_stability.hpp"
#include "quell/schedule/schedule_lqg.hpp"
#include "quell/schedule/scheduled_controller.hpp"
#include "quell_test/example_paths.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using testing::matrices_near;
using testing::thrown_message;

constexpr double kDegree = std::numbers::pi / 180.0;
// Sums of a few products of O(1) numbers: rounding only.
constexpr double kRounding = 1e-14;
// The same modal analysis in another basis: the eigensolver's rounding of ω (rad/s).
constexpr double kSameModes = 1e-9;

// The 2L2JM: both joint torques in, the tip and both links' rotations out (the rigid modes seen,
// so (A, C) is detectable), 6 modes (2 rigid, 4 flexible).
struct TwoLink {
  fem::Structure structure = fem::read_structure(testing::example("two_link/structure.yaml"));
  std::vector<InputSpec> inputs{parse_input_spec("tau1=joint1:rz"),
                                parse_input_spec("tau2=torque(link2@0:rz,joint2:rz)")};
  std::vector<OutputSpec> outputs{parse_output_spec("tip:uy"), parse_output_spec("joint1:rz"),
                                  parse_output_spec("link2@0:rz")};
  ModalDamping damping = ModalDamping::uniform(0.005);

  std::vector<AlignedModalPlant> plants(const std::vector<double>& degrees,
                                        Eigen::Index modes = 6) const {
    std::vector<fem::Pose> poses;
    for (const double d : degrees) poses.push_back({{{"q2", d * kDegree}}});
    return aligned_modal_plants(structure, poses, inputs, outputs, damping, {.modes = modes});
  }
};

ScheduleWeights two_link_weights() {
  return {.Qy = Vector::Constant(3, 1e4).asDiagonal(),
          .R = Matrix::Identity(2, 2),
          .Qn = Matrix::Identity(2, 2),
          .Rn = 1e-6 * Matrix::Identity(3, 3)};
}

ScheduledController two_link_schedule(const TwoLink& arm, const std::vector<double>& degrees) {
  std::vector<double> grid;
  std::vector<StateSpace> plants;
  for (AlignedModalPlant& p : arm.plants(degrees)) {
    grid.push_back(p.pose.values.at("q2"));
    plants.push_back(std::move(p.sys));
  }
  return schedule_lqg("q2", grid, plants, two_link_weights());
}

TEST(ScheduledController, InterpolatesPlantAndGainsLinearly) {
  // x' = a x + u, y = x at θ = 0 and 1: a = −1, −3; K = 2, 4; L = 1, 3. At θ = 0.25 (t = 1/4):
  // a = −1.5, K = 2.5, L = 1.5, so the observer x̂' = (a − K − L) x̂ + L y = −5.5 x̂ + 1.5 y,
  // u = −2.5 x̂.
  const auto scalar = [](double v) { return Matrix::Constant(1, 1, v); };
  const ScheduledController c{.grid = {{"theta"}, {{0.0, 1.0}}},
                              .plants = {StateSpace(scalar(-1), scalar(1), scalar(1)),
                                         StateSpace(scalar(-3), scalar(1), scalar(1))},
                              .K = {scalar(2), scalar(4)},
                              .L = {scalar(1), scalar(3)}};
  const StateSpace k = scheduled_controller_at(c, 0.25);
  EXPECT_NEAR(k.A()(0, 0), -5.5, kRounding);
  EXPECT_NEAR(k.B()(0, 0), 1.5, kRounding);
  EXPECT_NEAR(k.C()(0, 0), -2.5, kRounding);
  EXPECT_EQ(k.D()(0, 0), 0.0);
  // at the grid values: a − K − L = −4 and −10
  EXPECT_EQ(scheduled_controller_at(c, 0.0).A()(0, 0), -4.0);
  EXPECT_EQ(scheduled_controller_at(c, 1.0).A()(0, 0), -10.0);
  EXPECT_EQ(thrown_message<InvalidArgument>([&] { (void)scheduled_controller_at(c, 1.5); }),
            "schedule theta: theta = 1.5 is outside the grid [0, 1]");
  ScheduledController descending = c;
  descending.grid.values = {{1.0, 0.0}};
  EXPECT_THAT(thrown_message<InvalidArgument>([&] { check_schedule(descending); }),
              HasSubstr("strictly increasing"));
}

TEST(AlignedModalPlants, AreEachPosesModalPlantInAnotherBasis) {
  const TwoLink arm;
  const std::vector<AlignedModalPlant> plants = arm.plants({0, 30, 60, 90});
  for (const AlignedModalPlant& p : plants) {
    const ModalSolution own =
        modal_analysis(fem::assemble(fem::structure_at_pose(arm.structure, p.pose)), {.modes = 10});
    ASSERT_EQ(p.rigid_modes, 2);
    EXPECT_EQ(p.sys.nx(), 12);
    // the aligned modes are modes of the pose: each one's ω is among the pose's own
    for (Eigen::Index j = 0; j < p.omega.size(); ++j)
      EXPECT_LE((own.omega.array() - p.omega(j)).abs().minCoeff(),
                kSameModes * std::max(1.0, p.omega(j)))
          << "mode " << j + 1;
    // A's blocks carry the aligned ω: [0 1; −ω² −2ζω]
    for (Eigen::Index j = 0; j < p.omega.size(); ++j)
      EXPECT_NEAR(-p.sys.A()(2 * j + 1, 2 * j), p.omega(j) * p.omega(j),
                  kSameModes * std::max(1.0, p.omega(j) * p.omega(j)));
  }
}

TEST(AlignedModalPlants, KeepTheSignsOfTheRowsBetweenSmallSteps) {
  // Oracle: a mode shape moves a little in 5°, so its rows at the inputs and outputs (B, C) move
  // a little; an eigensolver's free sign or a reordering would jump by twice a row.
  const TwoLink arm;
  std::vector<double> degrees;
  for (int d = 0; d <= 90; d += 5) degrees.push_back(d);
  const std::vector<AlignedModalPlant> plants = arm.plants(degrees);
  for (std::size_t k = 1; k < plants.size(); ++k)
    for (Eigen::Index j = 2 * plants[k].rigid_modes; j < plants[k].sys.nx(); j += 2) {
      const Eigen::VectorXd before = plants[k - 1].sys.C().col(j);
      const Eigen::VectorXd after = plants[k].sys.C().col(j);
      EXPECT_LT((after - before).norm(), 0.5 * before.norm())
          << "mode " << j / 2 + 1 << " from " << degrees[k - 1] << " to " << degrees[k] << " deg";
    }
}

TEST(AlignedModalPlants, FollowTheAxialModeThatTheRawMacLoses) {
  // Oracle: quell::track_modes (the raw MAC over all DOFs) loses the 2L2JM's 12th mode, its first
  // axial mode (631 Hz straight), within 1° of q2 = 0; scaled by √Mᵢᵢ the pairing follows it in
  // 3° steps, and its frequency moves continuously (by less than 1% a step).
  const TwoLink arm;
  std::vector<double> degrees;
  for (int d = 0; d <= 30; d += 3) degrees.push_back(d);
  const std::vector<AlignedModalPlant> plants = arm.plants(degrees, 20);
  ASSERT_EQ(plants.size(), degrees.size());
  EXPECT_NEAR(plants.front().omega(11) / (2 * std::numbers::pi), 630.952, 1e-3);
  for (std::size_t k = 1; k < plants.size(); ++k)
    EXPECT_NEAR(plants[k].omega(11) / plants[k - 1].omega(11), 1.0, 0.01) << degrees[k] << " deg";
}

TEST(ScheduleLqg, AtAGridValueIsThePointDesign) {
  const TwoLink arm;
  const ScheduledController c = two_link_schedule(arm, {0, 30, 60, 90});
  const ScheduleWeights w = two_link_weights();
  const std::vector<double>& grid = c.grid.values.front();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const StateSpace& p = c.plants[i];
    const QuadraticWeights q = output_weights(p, w.Qy, w.R);
    const LqgDesign point =
        lqg(p, {.Q = q.Q, .R = q.R, .N = q.N, .G = p.B(), .Qn = w.Qn, .Rn = w.Rn, .Nn = {}});
    const StateSpace k = scheduled_controller_at(c, grid[i]);
    EXPECT_TRUE(matrices_near(k.A(), point.controller.A(), 0.0)) << grid[i];
    EXPECT_TRUE(matrices_near(k.B(), point.controller.B(), 0.0)) << grid[i];
    EXPECT_TRUE(matrices_near(k.C(), point.controller.C(), 0.0)) << grid[i];
  }
}

TEST(FrozenPoseStability, TheScheduleKeepsTheTwoLinkStableBetweenItsPoints) {
  const TwoLink arm;
  const ScheduledController c = two_link_schedule(arm, {0, 30, 60, 90});
  // the plant at every frozen pose with the design's 6 modes, built at that pose on its own
  // (one pose: no alignment; the closed loop's poles do not depend on the plant's basis)
  const FrozenStability s = frozen_pose_stability(
      c, [&](const std::vector<double>& q) { return arm.plants({q[0] / kDegree}).front().sys; }, 5);
  ASSERT_EQ(s.loops.size(), 4u + 3u * 5u);
  for (const FrozenLoop& loop : s.loops)
    EXPECT_TRUE(loop.stable) << "q2 = " << loop.values[0] / kDegree << " deg, max Re "
                             << loop.worst_pole_margin;
  EXPECT_TRUE(s.stable);
  EXPECT_LT(s.worst.worst_pole_margin, 0.0);
  for (const FrozenLoop& loop : s.loops)
    EXPECT_LE(loop.worst_pole_margin, s.worst.worst_pole_margin);
}

TEST(FrozenPoseStability, SeesTheSpilloverOfModesTheDesignLeftOut) {
  // The 6-mode design closed around the 12-mode plant: the modes it does not model are driven
  // unstable (observation and control spillover, Balas, IEEE TAC 23(4), 1978) at q2 = 0.
  const TwoLink arm;
  const ScheduledController c = two_link_schedule(arm, {0, 30, 60, 90});
  const FrozenStability s = frozen_pose_stability(
      c, [&](const std::vector<double>& q) { return arm.plants({q[0] / kDegree}, 12).front().sys; },
      0);
  EXPECT_FALSE(s.stable);
  EXPECT_GT(s.worst.worst_pole_margin, 0.0);
}

}  // namespace
}  // namespace quell
