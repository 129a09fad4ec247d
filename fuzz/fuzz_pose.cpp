// libFuzzer harness: the pose strings of `--pose` (quell::fem::parse_pose, "q2=30deg,q4=0.25")
// and `--poses` (parse_pose_sweep, "q3=0:15:90deg") on the 5-DOF arm of examples/five_dof_arm
// (QUELL_FUZZ_ARM: four revolute joints and a prismatic one), and the arm at a parsed pose
// (structure_at_pose, the forward kinematics of the joint frames).
#include "fuzz_input.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/pose.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const quell::fem::Structure arm = quell::fem::read_structure(QUELL_FUZZ_ARM);
  const std::string_view text = quell::fuzz::text_of(data, size);
  quell::fuzz::run([&] {
    const quell::fem::Pose pose = quell::fem::parse_pose(arm, text);
    quell::fem::format_pose(arm, pose);
    quell::fem::structure_at_pose(arm, pose);
  });
  return quell::fuzz::run([&] { quell::fem::parse_pose_sweep(arm, text); });
}
