// quell's own 5-DOF arm (examples/five_dof_arm/arm.yaml) yawed by joint 1: a rigid rotation of the
// whole arm about the vertical (base column included), so its modes are those of q1 = 0 — the
// same frequencies and, with the lateral axis written in the frame of q1, the same kinds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/mode_classification.hpp"
#include "quell_test/example_paths.hpp"

namespace quell {
namespace {

// Relative agreement of the frequencies of one model and its rotated copy: rounding, far below any
// modelling change. The arm's stiffnesses span ~10 decades (hinge 2 at 1.4e10 N·m/rad, the
// effector's Iy at 1.4e-9 m⁴), so the rounding of K and M built in rotated axes reaches ω with a
// large factor: the shift-invert Lanczos (tolerance 1e-14) gives 1e-9 at the pose of Table 2.2
// and 4e-8 (measured) at q3 = 20°, q4 = 0.2 m, where no element lies along a global axis.
constexpr double kSameFrequencyAtTable22 = 1e-9;
constexpr double kSameFrequencyOffAxes = 1e-7;

// Oracle: invariance under a rigid rotation (the arm's supports fix all six components of the
// base, which a rotation about z maps onto themselves) — the modes at q1 = 30° and 90° are those
// at q1 = 0 (also with q3 = 20° and q4 = 0.2 m, off the pose of Table 2.2), mode for mode,
// including the lateral/vertical/ball_screw kinds of Table 2.2.
TEST(FiveDofArm, YawByJointOneKeepsFrequenciesAndKinds) {
  const fem::Structure arm = fem::read_structure(testing::example("five_dof_arm/arm.yaml"));
  using PoseTolerance = std::pair<std::string, double>;  // the pose besides q1, its tolerance
  for (const auto& [rest, tolerance] : {PoseTolerance{"", kSameFrequencyAtTable22},
                                        PoseTolerance{",q3=20deg,q4=0.2", kSameFrequencyOffAxes}}) {
    std::vector<ModalSolution> modes;
    std::vector<std::vector<ModeClass>> kinds;
    for (const char* yaw : {"q1=0deg", "q1=30deg", "q1=90deg"}) {
      const fem::Structure posed =
          fem::structure_at_pose(arm, fem::parse_pose(arm, std::string(yaw) + rest));
      const fem::FeModel fe = fem::assemble(posed);
      modes.push_back(
          modal_analysis(fe, {.modes = 10, .method = EigenMethod::sparse, .tolerance = 1e-14}));
      kinds.push_back(classify_modes(fe, modes.back()));
    }
    for (std::size_t p = 1; p < modes.size(); ++p)
      for (Eigen::Index k = 0; k < 10; ++k) {
        EXPECT_NEAR(modes[p].omega(k) / modes[0].omega(k), 1.0, tolerance)
            << "pose " << p << rest << ", mode " << k + 1;
        EXPECT_EQ(mode_kind_name(kinds[p][std::size_t(k)]),
                  mode_kind_name(kinds[0][std::size_t(k)]))
            << "pose " << p << rest << ", mode " << k + 1;
      }
  }
}

}  // namespace
}  // namespace quell
