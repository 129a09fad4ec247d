// Pose variables in a sweep (docs/sweep.md "Pose variables"): `--over q2=0:30:90deg` names a
// joint variable of the case's structure (docs/structure-format.md `joint_variables`; the joint
// space of Siciliano et al., "Robotics", Springer 2009, §2.8) instead of a field of the case file.
// A swept path without '.' or '[' is a pose variable (no field of a case file is at its top
// level); the point's values are set into the case's `model.pose`, replacing the case's values of
// those variables and keeping its others, and checked against the structure's joint variables.
//
//   spec.model.pose = pose_with_values(spec.model.pose, {"q2"}, {std::numbers::pi / 6});
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "quell/study/model_spec.hpp"

namespace quell::sweep {

// True for a swept path that names a joint variable: no '.' and no '[' ("q2", not "model.zeta").
bool is_pose_variable(std::string_view path);

// The pose text `pose` ("NAME=VALUE,...", the form of model.pose; may be empty) with each of
// `names` set to its entry of `values` (radians or metres, as parse_joint_value reads a plain
// number: the shortest decimal that reads back as the same double, fmt's {}): an entry of `pose`
// for one of `names` is replaced, the others kept in their order, new names appended in the order
// given. Throws InvalidArgument when names and values differ in size or an entry of `pose` has no
// '='.
std::string pose_with_values(std::string_view pose, const std::vector<std::string>& names,
                             const std::vector<double>& values);

// Checks that `model` can take the pose variables `names`: a structure as its source
// (study::is_structure) whose joint variables include them, the pose `model.pose` in their
// ranges (fem::parse_pose). Throws InvalidArgument "--over NAME: ..." naming the case's source
// and, from parse_pose, the joint, the value and the range or the nearest joint name.
void check_pose_variables(const study::ModelSpec& model, const std::vector<std::string>& names,
                          std::string_view case_source);

}  // namespace quell::sweep
