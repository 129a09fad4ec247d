// Pose variables in a sweep (docs/sweep.md "Pose variables"): the point's structure placed at the
// swept pose, and its modes tracked by MAC from the grid's first point. Oracles: the pose text
// written by hand, the step counts of the tracking path by arithmetic, the modal analysis of the
// structure placed at the pose directly (fem::structure_at_pose, a second path to the model), and
// track_modes over the grid's poses (30° steps, not the sweep's 5° path).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/mode_tracking.hpp"
#include "quell/sweep/pose_tracking.hpp"
#include "quell/sweep/pose_variables.hpp"
#include "quell/sweep/run_sweep.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/sweep_case.hpp"
#include "thrown_message.hpp"

namespace quell::sweep {
namespace {

using ::testing::HasSubstr;
using testing::thrown_message;

// The same modal analysis of the same structure at the same pose: the eigensolver's rounding.
constexpr double kSameModes = 1e-9;
constexpr Eigen::Index kModes = 8;

std::string two_link() { return testing::example("two_link/structure.yaml").string(); }

SweepCase two_link_case() {
  return {.text = "model:\n  source: '" + two_link() +
                  "'\n  modes: 8\n  inputs: [tau=joint1:rz]\n  outputs: [tip:uy]\n",
          .source = "arm.yaml"};
}

TEST(PoseVariables, AreThePathsWithoutDotsOrBrackets) {
  EXPECT_TRUE(is_pose_variable("q2"));
  EXPECT_FALSE(is_pose_variable("model.zeta"));
  EXPECT_FALSE(is_pose_variable("sines[0]"));
  EXPECT_FALSE(is_pose_variable(""));
}

TEST(PoseVariables, ReplaceTheCasesValuesAndKeepItsOthers) {
  EXPECT_EQ(pose_with_values("", {"q2"}, {0.5}), "q2=0.5");
  EXPECT_EQ(pose_with_values("q2=30deg,q4=0.25", {"q2"}, {1.0}), "q4=0.25,q2=1");
  EXPECT_EQ(pose_with_values("q4=0.25", {"q2", "q3"}, {0.1, -2.0}), "q4=0.25,q2=0.1,q3=-2");
  EXPECT_EQ(thrown_message<InvalidArgument>([] { (void)pose_with_values("q2", {"q3"}, {1.0}); }),
            "model.pose 'q2': the entry 'q2' has no '='");
}

TEST(TrackingPath, TakesTheFewestEqualStepsOfAtMostFiveDegrees) {
  const fem::Structure s = fem::read_structure(two_link());
  const auto at = [](double degrees) {
    return fem::Pose{{{"q2", degrees * std::numbers::pi / 180.0}}};
  };
  EXPECT_EQ(tracking_path(s, at(0), at(0)).size(), 1u);
  EXPECT_EQ(tracking_path(s, at(0), at(5)).size(), 2u);                  // 5° is one step
  EXPECT_EQ(tracking_path(s, at(0), at(90)).size(), 19u);                // 18 steps of 5°
  const std::vector<fem::Pose> down = tracking_path(s, at(30), at(-3));  // 33°: 7 steps of 33/7°
  ASSERT_EQ(down.size(), 8u);
  EXPECT_NEAR(down[1].values.at("q2"), (30.0 - 33.0 / 7.0) * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(down.back().values.at("q2"), at(-3).values.at("q2"));
}

TEST(PoseSweep, EachPointIsTheStructurePlacedAtItsPose) {
  const SweepGrid grid = cartesian_grid({parse_sweep_variable("q2=0:30:90deg")});
  const fem::Structure s = fem::read_structure(two_link());
  const ModeTracking by_grid =
      track_modes(s, fem::parse_pose_sweep(s, "q2=0:30:90deg"), {.modes = kModes});
  for (Eigen::Index k = 0; k < grid.values.rows(); ++k) {
    const PointRecord r = run_point(two_link_case(), grid, k);
    ASSERT_EQ(r.error, "");
    const fem::Pose pose{{{"q2", grid.values(k, 0)}}};
    const ModalSolution direct =
        modal_analysis(fem::assemble(fem::structure_at_pose(s, pose)), {.modes = kModes});
    ASSERT_EQ(r.arrays[0].size(), std::size_t(kModes));
    ASSERT_EQ(r.arrays[2].size(), std::size_t(kModes));
    for (Eigen::Index j = 0; j < kModes; ++j) {
      const double f = direct.omega(j) / (2 * std::numbers::pi);
      EXPECT_NEAR(r.arrays[0][std::size_t(j)], f, kSameModes * std::max(1.0, f));
      const double followed = by_grid.poses[std::size_t(k)].frequencies_hz(j);
      EXPECT_NEAR(r.arrays[2][std::size_t(j)], followed, kSameModes * std::max(1.0, followed));
      EXPECT_EQ(r.arrays[3][std::size_t(j)],
                double(by_grid.poses[std::size_t(k)].order[std::size_t(j)] + 1));
      // the tracked frequency is the point's mode of that number (from an analysis of 12
      // candidate modes, the study's of 8: the same to the eigensolver's rounding)
      EXPECT_NEAR(r.arrays[2][std::size_t(j)],
                  r.arrays[0][std::size_t(r.arrays[3][std::size_t(j)]) - 1],
                  kSameModes * std::max(1.0, followed));
      EXPECT_GE(r.arrays[4][std::size_t(j)], 0.5);
    }
  }
}

TEST(PoseSweep, ABadPoseVariableIsNamed) {
  const SweepGrid unknown = cartesian_grid({parse_sweep_variable("q3=0,1")});
  EXPECT_THAT(thrown_message<InvalidArgument>([&] { check_points(two_link_case(), unknown); }),
              HasSubstr("--over q3: pose: "));
  const SweepGrid outside = cartesian_grid({parse_sweep_variable("q2=0,200deg")});
  EXPECT_THAT(thrown_message<InvalidArgument>([&] { check_points(two_link_case(), outside); }),
              HasSubstr("--over q2: pose: q2 = 200 deg is outside its range"));
  const SweepGrid on_table = cartesian_grid({parse_sweep_variable("q2=0,1")});
  EXPECT_THAT(
      thrown_message<InvalidArgument>([&] { check_points(testing::small_case(), on_table); }),
      HasSubstr("--over q2: small.yaml's model is "));
}

}  // namespace
}  // namespace quell::sweep
