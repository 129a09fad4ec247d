// The test fixture of a schedule over two variables (tests/schedule): examples/three_link
// designed over q2 × q3 on the aligned modal basis, and its plant at any pose.
#pragma once

#include <numbers>

#include "quell/fem/structure.hpp"
#include "quell/schedule/aligned_modal_plants.hpp"
#include "quell/schedule/schedule_lqg.hpp"
#include "quell/schedule/scheduled_controller.hpp"
#include "quell_test/example_paths.hpp"

namespace quell::testing {

inline constexpr double kThreeLinkDegree = std::numbers::pi / 180.0;

// examples/three_link: the 2L2JM of thesis §3.2 with a third link, q2 and q3; the three joint
// torques in, the tip and the three links' rotations out (the rigid modes seen).
struct ThreeLink {
  fem::Structure structure = fem::read_structure(testing::example("three_link/structure.yaml"));
  std::vector<InputSpec> inputs{parse_input_spec("tau1=joint1:rz"),
                                parse_input_spec("tau2=torque(link2@0:rz,joint2:rz)"),
                                parse_input_spec("tau3=torque(link3@0:rz,joint3:rz)")};
  std::vector<OutputSpec> outputs{parse_output_spec("tip:uy"), parse_output_spec("joint1:rz"),
                                  parse_output_spec("link2@0:rz"), parse_output_spec("link3@0:rz")};
  ModalDamping damping = ModalDamping::uniform(0.005);
  // 15° steps (at 30° the two ways to (30°, 30°) disagree on mode 5: the test below)
  ScheduleGrid grid{
      {"q2", "q3"},
      {{0.0, 15 * kThreeLinkDegree, 30 * kThreeLinkDegree}, {0.0, 15 * kThreeLinkDegree}}};
  static constexpr Eigen::Index kModes = 7;  // 3 rigid, 4 flexible

  ScheduledController schedule() const {
    std::vector<StateSpace> plants;
    for (AlignedModalPlant& p :
         aligned_modal_plants(structure, grid, {}, inputs, outputs, damping, {.modes = kModes}))
      plants.push_back(std::move(p.sys));
    return schedule_lqg(grid, plants,
                        {.Qy = Vector::Constant(4, 1e4).asDiagonal(),
                         .R = Matrix::Identity(3, 3),
                         .Qn = Matrix::Identity(3, 3),
                         .Rn = 1e-6 * Matrix::Identity(4, 4)});
  }
  // the plant at one pose on its own (no alignment: the loop's poles do not depend on the basis)
  StateSpace plant_at(const std::vector<double>& q) const {
    return aligned_modal_plants(structure, {fem::Pose{{{"q2", q[0]}, {"q3", q[1]}}}}, inputs,
                                outputs, damping, {.modes = kModes})
        .front()
        .sys;
  }
};

}  // namespace quell::testing
