// The locked/free state of a structure's joints for one analysis: the thesis analyses the same
// 5-DOF arm with every joint locked (section 2.1, Table 2.2) and with joints 2 and 3 free
// (section 3.5, Appendix J.3). The hinges that joint variables turn (JointVariable::joint) are
// free as the file describes them (their stiffness, damping) or locked (a rigid connection).
//
//   const Structure locked = with_free_joints(s, {});             // section 2.1
//   const Structure free23 = with_free_joints(s, {"q2", "q3"});   // section 3.5
#pragma once

#include <string>
#include <vector>

#include "quell/fem/structure.hpp"

namespace quell::fem {

// `structure` with the hinges of the joint variables named in `free` as written and the hinges of
// every other joint variable locked (Joint::revolute = false: nothing released). Hinges no joint
// variable names keep their state. The declared `mechanisms` drops by the links a locked hinge
// without stiffness released (one rotation each: exact for a serial chain; a hinge in a closed
// loop may need another count, which assemble() then reports). Throws InvalidArgument naming the
// entry for a name that is not a joint variable (with the nearest one), a variable without a
// hinge (`joint:`), or a name given twice.
Structure with_free_joints(const Structure& structure, const std::vector<std::string>& free);

}  // namespace quell::fem
