// libFuzzer harness: the structure file reader (YAML, quell::fem::parse_structure; docs/formats),
// with its joint_variables (revolute and prismatic, their parents and ranges), parts and
// lateral_axis, and the structure at its own pose (structure_at_pose: the forward kinematics of
// the joint frames the file defines).
#include "fuzz_input.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/structure.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quell::fuzz::run([&] {
    const quell::fem::Structure s =
        quell::fem::parse_structure(quell::fuzz::text_of(data, size), "structure.yaml");
    quell::fem::structure_at_pose(s, {});
  });
}
