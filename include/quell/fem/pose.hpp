// Pose: the values of a structure's joint variables (docs/structure-format.md `joint_variables`),
// a revolute joint's angle [rad] or a prismatic joint's extension [m] by name — the joint space
// of a serial chain (Siciliano, Sciavicco, Villani, Oriolo, "Robotics: Modelling, Planning and
// Control", Springer 2009, §2.8). A variable a pose does not name keeps the structure's value.
//
//   const Pose pose = parse_pose(structure, "q2=30deg,q4=0.25");  // q2 = π/6 rad, q4 = 0.25 m
//   const Structure bent = structure_at_pose(structure, pose);    // forward_kinematics.hpp
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "quell/fem/structure.hpp"

namespace quell::fem {

struct Pose {
  // joint variable name → angle [rad] (revolute) or extension [m] (prismatic)
  std::map<std::string, double, std::less<>> values;
};

// A joint value as written: a number (radians for a revolute joint, metres for a prismatic one)
// or, for a revolute joint, a number with the suffix `deg` ("30deg", "-1.5deg"). `what` names the
// value in messages. Throws InvalidArgument "WHAT: ..." for anything else (an empty or non-finite
// number, another suffix, `deg` on an extension).
double parse_joint_value(std::string_view text, JointVariableType type, std::string_view what);

// A pose from "NAME=VALUE,NAME=VALUE,..." (parse_joint_value per value). Throws InvalidArgument,
// naming the joint and the value, for a malformed item, an unknown joint (with the nearest name),
// a joint named twice, or a value outside the joint's range (check_pose).
Pose parse_pose(const Structure& structure, std::string_view text);

// Throws InvalidArgument "pose: ..." when `pose` names a joint variable the structure does not
// have (naming the nearest one), a non-finite value, or a value outside its variable's range
// (naming the joint, the value and the range, in degrees for an angle).
void check_pose(const Structure& structure, const Pose& pose);

// The value of variable `variable` in `pose`, the structure's own value if the pose omits it.
double pose_value(const Structure& structure, const Pose& pose, int variable);

// A joint value for messages: "30 deg" for an angle, "0.25 m" for an extension.
std::string format_joint_value(JointVariableType type, double value);
// A pose for messages: "q2=30 deg,q4=0.25 m", or "the structure's own pose" when it is empty.
// Throws InvalidArgument as check_pose for a joint the structure does not have.
std::string format_pose(const Structure& structure, const Pose& pose);

// A sweep of one joint variable, "NAME=START:STEP:STOP" (each number as parse_joint_value; a
// `deg` on STOP alone applies to all three: "q3=0:15:90deg"): the poses `base` with NAME at
// START, START + STEP, ... up to STOP (included when the steps reach it to 1e-9 of a step).
// Throws InvalidArgument naming the text for a malformed sweep, STEP <= 0, STOP < START, more
// than 10000 poses, and as parse_pose / check_pose for the joint and the range.
std::vector<Pose> parse_pose_sweep(const Structure& structure, std::string_view text,
                                   const Pose& base = {});

}  // namespace quell::fem
