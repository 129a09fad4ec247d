// The modes of a sweep's point tracked by MAC across the grid (docs/sweep.md "Pose variables"):
// from the pose of the grid's first point to the point's pose along the straight line in joint
// space, in steps of at most kTrackingStepAngle per angle and kTrackingStepExtension per
// extension, each step's modes paired with the previous step's by the modal assurance criterion
// (quell/modal/mode_tracking.hpp: Allemang & Brown 1982, Kuhn's assignment), over the DOFs
// scaled by √diag(M) (mass_scaling). Each point is
// tracked on its own from the first point, so its record depends on nothing that another thread,
// shard or MPI rank computes: "mode 3" is the same mode shape family at every point.
//
//   const PointModeTracking t = track_point_modes(point_spec(c, grid, 0).model,
//                                                 point_spec(c, grid, k).model);
//   t.frequencies_hz[j]  // the first point's mode j (ascending there) at point k
#pragma once

#include <numbers>
#include <string>
#include <vector>

#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/study/model_spec.hpp"

namespace quell::sweep {

// The largest step of a revolute variable along a tracking path [rad]: 5°, within which the
// 2L2JM's lowest 20 modes keep a mass-scaled MAC ≥ 0.52 with themselves from q2 = 0 to 180°
// (measured; at 6° its 12th, the first axial mode of the straight arm, falls to 0.43).
inline constexpr double kTrackingStepAngle = 5.0 * std::numbers::pi / 180.0;
// The largest step of a prismatic variable [m].
inline constexpr double kTrackingStepExtension = 0.02;

// The poses from `from` to `to` (both included) on the straight line in joint space, the fewest
// equal steps that move no revolute variable more than kTrackingStepAngle and no prismatic one
// more than kTrackingStepExtension; {from} when they are equal. Throws InvalidArgument as
// check_pose.
std::vector<fem::Pose> tracking_path(const fem::Structure& structure, const fem::Pose& from,
                                     const fem::Pose& to);

struct PointModeTracking {
  std::vector<double> frequencies_hz;  // the model's modes in the first point's ascending order
  std::vector<double> order;           // each one's 1-based number in ascending order here
  std::vector<double> mac;             // each one's smallest MAC along the path (1: rigid)
  // each one's kind at the point (quell::classify_modes of the point's model, mode_kind_name:
  // rigid, vertical, lateral, axial, torsional, or the name of the part holding most of its
  // kinetic energy, `ball_screw`)
  std::vector<std::string> kinds;
};

// The lowest `modes` modes of `point`'s model (those of its study) tracked from `first`'s pose
// along tracking_path (quell::track_modes of the structure with the models' free joints). Both
// must be structure models of the same source and free joints. Throws FileError as
// read_structure, InvalidArgument as check_pose and for two sources, NumericalError as
// track_modes when a mode loses its shape between two steps.
PointModeTracking track_point_modes(const study::ModelSpec& first, const study::ModelSpec& point,
                                    Eigen::Index modes);

}  // namespace quell::sweep
