// Mode tracking of a sweep's point along the straight joint-space path from the grid's first
// point (quell::track_modes: MAC pairing step to step, Allemang & Brown 1982).
#include "quell/sweep/pose_tracking.hpp"

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/modal/mode_tracking.hpp"

namespace quell::sweep {
namespace {

// A step count that a rounding error of the quotient does not raise by one (5° / 5° is 1).
constexpr double kStepSlack = 1e-9;

}  // namespace

std::vector<fem::Pose> tracking_path(const fem::Structure& structure, const fem::Pose& from,
                                     const fem::Pose& to) {
  fem::check_pose(structure, from);
  fem::check_pose(structure, to);
  const auto& variables = structure.joint_variables;
  std::vector<double> start, change;
  int steps = 0;
  for (int j = 0; j < int(variables.size()); ++j) {
    start.push_back(fem::pose_value(structure, from, j));
    change.push_back(fem::pose_value(structure, to, j) - start.back());
    const double step = variables[std::size_t(j)].type == fem::JointVariableType::revolute
                            ? kTrackingStepAngle
                            : kTrackingStepExtension;
    steps = std::max(steps, int(std::ceil(std::abs(change.back()) / step - kStepSlack)));
  }
  std::vector<fem::Pose> path{from};
  for (int i = 1; i < steps; ++i) {
    fem::Pose pose;
    for (std::size_t j = 0; j < variables.size(); ++j)
      pose.values[variables[j].name] = start[j] + change[j] * double(i) / double(steps);
    path.push_back(std::move(pose));
  }
  if (steps > 0) path.push_back(to);
  return path;
}

PointModeTracking track_point_modes(const study::ModelSpec& first, const study::ModelSpec& point,
                                    Eigen::Index modes) {
  require(first.source == point.source && first.free_joints == point.free_joints,
          "track_point_modes: the first point's model ({}, free joints '{}') is not the point's "
          "({}, '{}')",
          first.source, first.free_joints, point.source, point.free_joints);
  study::ModelSpec drawn = point;
  drawn.pose.clear();
  const fem::Structure structure = study::model_structure(drawn);
  const std::vector<fem::Pose> path = tracking_path(
      structure, fem::parse_pose(structure, first.pose), fem::parse_pose(structure, point.pose));
  const ModeTracking tracking =
      track_modes(structure, path, {.modes = modes, .mass_scaled = true, .classify = true});
  const TrackedPose& at = tracking.poses.back();
  PointModeTracking result{
      .frequencies_hz = std::vector<double>(at.frequencies_hz.begin(), at.frequencies_hz.end()),
      .kinds = at.kinds};
  Vector smallest = Vector::Ones(at.mac.size());
  for (const TrackedPose& step : tracking.poses) smallest = smallest.cwiseMin(step.mac);
  result.mac.assign(smallest.begin(), smallest.end());
  for (const int k : at.order) result.order.push_back(double(k + 1));
  return result;
}

}  // namespace quell::sweep
