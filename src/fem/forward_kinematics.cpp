// Forward kinematics of the joint variables (Siciliano et al., "Robotics: Modelling, Planning and
// Control", Springer 2009, §2.7 composition of homogeneous transformations, §2.8 direct
// kinematics of an open chain), and the structure placed at a pose.
#include "quell/fem/forward_kinematics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "fem/prismatic_joint.hpp"
#include "quell/base/error.hpp"

namespace quell::fem {
namespace {

// A link shorter than this fraction of the structure's size has zero length; an `up` closer
// than this sine to the link is parallel to it (the reader's thresholds).
constexpr double kZeroLinkLength = 1e-12;
constexpr double kParallelSine = 1e-6;

std::string pose_text(const Structure& s, const Pose& pose) {
  return pose.values.empty() ? format_pose(s, pose) : "pose " + format_pose(s, pose);
}

}  // namespace

std::vector<Eigen::Isometry3d> joint_frames(const Structure& structure, const Pose& pose) {
  check_pose(structure, pose);
  std::vector<Eigen::Isometry3d> frames;
  frames.reserve(structure.joint_variables.size());
  for (std::size_t i = 0; i < structure.joint_variables.size(); ++i) {
    const JointVariable& v = structure.joint_variables[i];
    const double q = pose_value(structure, pose, int(i));
    Eigen::Isometry3d T =
        v.parent < 0 ? Eigen::Isometry3d::Identity() : frames[std::size_t(v.parent)];
    if (v.type == JointVariableType::revolute)
      T = T * Eigen::Translation3d(v.origin) * Eigen::AngleAxisd(q, v.axis);
    else
      T = T * Eigen::Translation3d(v.origin + q * v.axis);
    frames.push_back(T);
  }
  return frames;
}

Structure structure_at_pose(const Structure& structure, const Pose& pose) {
  const std::vector<Eigen::Isometry3d> frames = joint_frames(structure, pose);
  Structure s = structure;
  for (std::size_t i = 0; i < s.joint_variables.size(); ++i) {
    JointVariable& v = s.joint_variables[i];
    v.value = pose_value(structure, pose, int(i));
    if (v.joint >= 0 && s.dimension == Dimension::space)
      s.joints[std::size_t(v.joint)].axis =
          (v.parent < 0 ? Eigen::Matrix3d::Identity()
                        : Eigen::Matrix3d(frames[std::size_t(v.parent)].linear())) *
          v.axis;
  }
  if (s.lateral_frame >= 0)
    s.lateral_axis = frames[std::size_t(s.lateral_frame)].linear() * s.lateral_local;
  double size = 0.0;
  for (Node& node : s.nodes) {
    if (node.frame >= 0) node.position = frames[std::size_t(node.frame)] * node.local;
    size = std::max(size, node.position.norm());
  }
  for (Link& link : s.links) {
    const Eigen::Vector3d axis =
        s.nodes[std::size_t(link.to)].position - s.nodes[std::size_t(link.from)].position;
    require(axis.norm() > kZeroLinkLength * std::max(size, 1.0),
            "link '{}': zero length at {} (nodes '{}' and '{}' coincide)", link.name,
            pose_text(structure, pose), s.nodes[std::size_t(link.from)].name,
            s.nodes[std::size_t(link.to)].name);
    if (s.dimension == Dimension::plane) continue;
    const int frame = s.nodes[std::size_t(link.to)].frame;
    if (frame >= 0) link.up = frames[std::size_t(frame)].linear() * link.local_up;
    require(link.up.cross(axis.normalized()).norm() >= kParallelSine,
            "link '{}': its up vector is parallel to it at {}", link.name,
            pose_text(structure, pose));
  }
  for (const PrismaticJoint& joint : s.prismatic_joints)
    prismatic_geometry(s, joint, " at " + pose_text(structure, pose));
  return s;
}

}  // namespace quell::fem
