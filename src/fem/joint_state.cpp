// Locked and free joints per analysis (thesis section 2.1: all joints locked; section 3.5:
// joints 2 and 3 free): the hinges of the joint variables released or made rigid.
#include "quell/fem/joint_state.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "quell/base/error.hpp"
#include "quell/yaml/nearest_name.hpp"

namespace quell::fem {

Structure with_free_joints(const Structure& structure, const std::vector<std::string>& free) {
  std::vector<std::string> hinged;  // the variables that turn a hinge
  for (const JointVariable& v : structure.joint_variables)
    if (v.joint >= 0) hinged.push_back(v.name);
  for (std::size_t i = 0; i < free.size(); ++i) {
    const std::string& name = free[i];
    const auto v = std::find_if(structure.joint_variables.begin(), structure.joint_variables.end(),
                                [&](const JointVariable& x) { return x.name == name; });
    require(v != structure.joint_variables.end(),
            "free joints: unknown joint '{}'{} (the joints "
            "with a hinge are {})",
            name, suggestion(name, hinged), fmt::join(hinged, ", "));
    require(v->joint >= 0, "free joints: joint variable '{}' turns no hinge (give it `joint:`)",
            name);
    require(std::find(free.begin(), free.begin() + std::ptrdiff_t(i), name) ==
                free.begin() + std::ptrdiff_t(i),
            "free joints: '{}' is given twice", name);
  }
  Structure s = structure;
  for (const JointVariable& v : s.joint_variables) {
    if (v.joint < 0 || std::find(free.begin(), free.end(), v.name) != free.end()) continue;
    Joint& j = s.joints[std::size_t(v.joint)];
    if (!j.revolute) continue;
    if (j.stiffness == 0.0) s.mechanisms -= int(j.released.size());
    j.revolute = false;
    j.released.clear();
  }
  return s;
}

}  // namespace quell::fem
