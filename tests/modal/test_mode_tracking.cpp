// Mode tracking across poses (quell/modal/mode_tracking.hpp): a cantilever whose length is a
// prismatic joint variable, where the first axial mode crosses bending modes as it lengthens, and
// a telescope whose mesh follows its extension.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/mode_tracking.hpp"
#include "quell_test/example_paths.hpp"

namespace quell {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A 10 mm steel cantilever (thesis Table 3.1) of length 1 + q [m]: the tip in the frame of the
// prismatic variable q along x, so the one link stretches with q; 20 elements at every length.
const std::string kTelescopicCantilever = R"(
materials: {steel: {E: 2.0e11, rho: 7850}}
sections: {bar: {shape: rectangle, width: 0.01, height: 0.01}}
joint_variables:
  q: {type: prismatic, origin: [1, 0], axis: [1, 0], range: [-0.3, 0.6]}
nodes: {base: [0, 0], tip: {frame: q, at: [0, 0]}}
links: {beam: {from: base, to: tip, material: steel, section: bar, elements: 20}}
supports: {base: fixed}
)";

// Oracle: scaling laws of the FE model of a uniform beam with a fixed number of elements. The
// element matrices of length h = L/20 give axial K ∝ 1/L, M ∝ L, so ω ∝ 1/L exactly; bending
// K ∝ 1/L³ (rotations scaled by L: the same eigenvalue problem), M ∝ L, so ω ∝ 1/L². Axial and
// bending motions of a straight beam are decoupled, so the axial mode crosses the bending modes
// exactly (no veering): a tracked mode's f·L^p stays constant, p = 1 (axial) or 2 (bending).
// Sorted by frequency, the axial mode changes its number (checked: the test would fail on
// untracked modes).
TEST(ModeTracking, AxialModeKeepsItsIdentityAcrossBendingModes) {
  constexpr double kScaling = 1e-9;  // the laws are exact; eigensolver rounding ~1e-12
  const fem::Structure s = fem::parse_structure(kTelescopicCantilever);
  const std::vector<fem::Pose> poses = fem::parse_pose_sweep(s, "q=-0.2:0.05:0.5");
  ASSERT_EQ(poses.size(), 15u);
  const ModeTracking t = track_modes(s, poses, {.modes = 10});
  EXPECT_EQ(t.rigid_modes, 0);
  // At L = 0.8 the axial mode (√(E/ρ)/4L ≈ 1577 Hz) is the 8th, between bending modes 7 and 8.
  const int axial = 7;
  const auto length = [&](std::size_t k) { return 1.0 + poses[k].values.at("q"); };
  bool reordered = false;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    for (Eigen::Index j = 0; j < 10; ++j) {
      const double p = j == axial ? 1.0 : 2.0;
      EXPECT_NEAR(t.poses[k].frequencies_hz(j) * std::pow(length(k), p) /
                      (t.poses[0].frequencies_hz(j) * std::pow(length(0), p)),
                  1.0, kScaling)
          << "pose " << k << ", tracked mode " << j + 1;
      EXPECT_GT(t.poses[k].mac(j), 0.99);
    }
    reordered = reordered || t.poses[k].order[axial] != axial;
  }
  EXPECT_TRUE(reordered);
  EXPECT_EQ(t.poses.back().order[axial], 9);  // at L = 1.5 above bending mode 9
  // f·L of the axial mode: the closed form √(E/ρ)/4 within the mesh's 1e-3 (20 linear elements)
  EXPECT_NEAR(t.poses[0].frequencies_hz(axial) * length(0) / (std::sqrt(2.0e11 / 7850) / 4), 1.0,
              1e-3);
}

// Oracle: the contract — a step too large for the shapes to follow is a NumericalError naming
// the mode and the poses; bad sweeps and options are InvalidArgument.
// A telescope (docs/structure-format.md, prismatic joints): its bearing stations move with q, so
// the poses' meshes differ and the shapes are compared on the DOFs they share by name.
const std::string kTelescope = R"(
materials: {steel: {E: 2.0e11, rho: 7850}, aluminium: {E: 7.1e10, rho: 2770}}
sections:
  outer: {shape: rectangle, width: 0.02, height: 0.02}
  inner: {shape: rectangle, width: 0.015, height: 0.015}
joint_variables:
  q: {type: prismatic, axis: [1, 0], range: [0, 0.9]}
nodes: {root: [0, 0], tip: [1, 0], inner_root: {frame: q, at: [0, 0]}, inner_tip: {frame: q, at: [1, 0]}}
links:
  outer: {from: root, to: tip, material: steel, section: outer, elements: 10}
  inner: {from: inner_root, to: inner_tip, material: aluminium, section: inner, elements: 10}
joints:
  telescope: {type: prismatic, outer: outer, inner: inner, translation: 1e7, rotation: 1e4, drive: 1e6}
supports: {root: fixed}
)";

// Oracle: each tracked frequency at each pose is one of a modal analysis of the structure placed
// there (a second, direct computation of the modes the tracking chooses among: the lowest
// modes + extra_modes), each taken once.
TEST(ModeTracking, FollowsATelescopeWhoseMeshMoves) {
  const fem::Structure s = fem::parse_structure(kTelescope);
  const std::vector<fem::Pose> poses = fem::parse_pose_sweep(s, "q=0.2:0.05:0.4");
  const ModeTrackingOptions options{.modes = 6};
  const ModeTracking tracking = track_modes(s, poses, options);
  ASSERT_EQ(tracking.poses.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const ModalSolution direct = modal_analysis(fem::assemble(fem::structure_at_pose(s, poses[k])),
                                                {.modes = options.modes + options.extra_modes});
    std::vector<int> used;
    for (Eigen::Index j = 0; j < options.modes; ++j) {
      const int i = tracking.poses[k].order[std::size_t(j)];
      EXPECT_EQ(std::count(used.begin(), used.end(), i), 0) << "pose " << k << " mode " << j;
      used.push_back(i);
      EXPECT_NEAR(tracking.poses[k].frequencies_hz(j) * 2 * std::numbers::pi / direct.omega(i), 1.0,
                  1e-12)
          << "pose " << k << " mode " << j;
    }
  }
}

TEST(ModeTracking, BadInput) {
  const fem::Structure s = fem::parse_structure(kTelescopicCantilever);
  EXPECT_THROW((void)track_modes(s, {}), InvalidArgument);
  EXPECT_THROW((void)track_modes(s, fem::parse_pose_sweep(s, "q=0:0.1:0.2"), {.modes = 0}),
               InvalidArgument);
  EXPECT_THROW((void)track_modes(s, fem::parse_pose_sweep(s, "q=0:0.1:0.2"), {.max_halvings = -1}),
               InvalidArgument);
  EXPECT_THROW(
      (void)track_modes(s, fem::parse_pose_sweep(s, "q=0:0.1:0.2"), {.ambiguous_mac = 1.5}),
      InvalidArgument);
  const auto sweep_error = [&](const std::string& text) {
    try {
      (void)fem::parse_pose_sweep(s, text);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(sweep_error("q=0:0.1"), HasSubstr("expected NAME=START:STEP:STOP"));
  EXPECT_THAT(sweep_error("q=0:-0.1:0.5"), HasSubstr("expected STEP > 0"));
  EXPECT_THAT(sweep_error("q=0:0.1:0.9"),
              AllOf(HasSubstr("q = 0.7 m is outside its range"), HasSubstr("[-0.3 m, 0.6 m]")));
  EXPECT_THAT(sweep_error("r=0:0.1:0.2"), HasSubstr("unknown joint 'r'"));
  EXPECT_THAT(sweep_error("q=0:1:2deg"), HasSubstr("extension is in metres"));
  // From L = 0.7 to L = 1.6 in one step (not halved) the axial mode passes three bending modes
  // with shapes that a MAC threshold of 0.999 does not accept.
  try {
    (void)track_modes(s, fem::parse_pose_sweep(s, "q=-0.3:0.9:0.6"),
                      {.threshold = 0.9999, .max_halvings = 0});
    ADD_FAILURE() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("has no mode with MAC >= 0.9999"), HasSubstr("q=-0.3 m"),
                                HasSubstr("q=0.6 m")));
  }
}

// Oracle: a second tracking of the same modes — quell's 5-DOF arm over q3 = −30…30° in steps of
// 5° — at the poses of a tracking in steps of 15°, whose ball-screw modes near 62 Hz (modes 8, 9)
// are lost unless the ambiguous steps are halved (best MAC 0.49 < 0.5). Halved, each 15° pose
// gets the 5°-tracking's modes in the same order, and the frequencies to the eigensolver's
// rounding.
TEST(ModeTracking, HalvesAmbiguousStepsOfTheArm) {
  const fem::Structure arm = fem::read_structure(testing::example("five_dof_arm/arm.yaml"));
  const std::vector<fem::Pose> coarse = fem::parse_pose_sweep(arm, "q3=-30:15:30deg");
  EXPECT_THROW((void)track_modes(arm, coarse, {.modes = 10, .max_halvings = 0}), NumericalError);
  const ModeTracking halved = track_modes(arm, coarse, {.modes = 10});
  const ModeTracking fine = track_modes(arm, fem::parse_pose_sweep(arm, "q3=-30:5:30deg"),
                                        {.modes = 10, .max_halvings = 0});
  ASSERT_EQ(halved.poses.size(), 5u);
  ASSERT_EQ(fine.poses.size(), 13u);
  for (std::size_t k = 0; k < halved.poses.size(); ++k) {
    const TrackedPose& a = halved.poses[k];
    const TrackedPose& b = fine.poses[3 * k];
    EXPECT_EQ(a.order, b.order) << "pose " << k;
    for (Eigen::Index j = 0; j < 10; ++j)
      EXPECT_NEAR(a.frequencies_hz(j) / b.frequencies_hz(j), 1.0, 1e-9)
          << "pose " << k << ", mode " << j + 1;
    EXPECT_GE(a.mac.minCoeff(), 0.5) << "pose " << k;
  }
}

// Oracle: the raw MAC and the mass-scaled one on the same poses. The 2L2JM's 12th mode, its first
// axial mode (631 Hz straight), picks up link 2's bending rotations as joint 2 bends: over the
// raw DOFs (metres and radians) its MAC with itself 5° away is lost; scaled by √diag(M) every DOF
// counts by its inertia and the mode is followed, its frequency moving by less than 1% a step.
TEST(ModeTracking, MassScaledMacFollowsTheAxialModeOfTheBendingArm) {
  const fem::Structure arm = fem::read_structure(testing::example("two_link/structure.yaml"));
  const std::vector<fem::Pose> poses = fem::parse_pose_sweep(arm, "q2=0:5:30deg");
  EXPECT_THROW((void)track_modes(arm, poses, {.modes = 20, .max_halvings = 0}), NumericalError);
  const ModeTracking scaled = track_modes(arm, poses, {.modes = 20, .mass_scaled = true});
  ASSERT_EQ(scaled.poses.size(), 7u);
  EXPECT_NEAR(scaled.poses.front().frequencies_hz(11), 630.952, 1e-3);
  for (std::size_t k = 1; k < scaled.poses.size(); ++k) {
    EXPECT_NEAR(scaled.poses[k].frequencies_hz(11) / scaled.poses[k - 1].frequencies_hz(11), 1.0,
                0.01);
    EXPECT_GE(scaled.poses[k].mac.minCoeff(), 0.5);
  }
}

}  // namespace
}  // namespace quell
