// Mode tracking across poses: the modes of a configuration-dependent structure (its joint
// variables, quell/fem/forward_kinematics.hpp) at a sequence of poses, each flexible mode paired
// with the mode of the next pose of largest modal assurance criterion (quell/modal/
// modal_assurance.hpp: Allemang & Brown 1982; the one-to-one assignment of Kuhn 1955), so that a
// mode keeps its identity — "mode 2, 1st vertical" — where frequencies cross (the MAC-based
// tracking of parameter studies, e.g. Allemang, Sound and Vibration 37(8), 2003, §"mode
// tracking").
//
//   const Structure s = read_structure("arm.yaml");
//   const ModeTracking t = track_modes(s, parse_pose_sweep(s, "q3=0:15:90deg"), {.modes = 10});
//   t.poses[k].frequencies_hz(j)   // tracked mode j at pose k
#pragma once

#include <string>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/linalg/types.hpp"

namespace quell {

struct ModeTrackingOptions {
  Eigen::Index modes = 10;  // the lowest modes at the first pose (rigid included) to track
  // Candidates searched at each later pose: modes + extra_modes (a tracked mode may move up past
  // modes that were above it).
  Eigen::Index extra_modes = 4;
  double threshold = 0.5;  // a pairing below this MAC loses the mode (an error: smaller steps)
  // The MAC over the DOFs scaled by mass_scaling (the next pose's): DOFs of mixed units (m, rad)
  // counted by their inertia instead of their numbers.
  bool mass_scaled = false;
  // A step is ambiguous when a tracked mode's pairing has a MAC below max(ambiguous_mac,
  // threshold): it is then halved (tracked through the midpoint of the two poses in joint
  // space), each half again where it is ambiguous, at most max_halvings times (a 15° step down
  // to 0.94° with 4). The midpoints are not reported.
  double ambiguous_mac = 0.8;
  int max_halvings = 4;
  // TrackedPose::kinds: each tracked mode classified at each pose (classify_modes, the vertical of
  // vertical_axis) from the modal analysis the tracking does there.
  bool classify = false;
};

// √diag(M) of an FE model: DOF weights for a mass-scaled MAC, the lumped form of the
// cross-orthogonality φᵃᵀMφᵇ (Allemang, Sound and Vibration 37(8), 2003, on weighted MAC). Over
// the raw DOFs, which mix metres and radians, the rotations of bending dominate a MAC: the
// 2L2JM's first axial mode (631 Hz straight) keeps a raw MAC of 0.01 with itself 3° away.
Vector mass_scaling(const fem::FeModel& fe);

// One pose of a tracking: the tracked modes' frequencies, the MAC of each with its mode at the
// previous pose (1 at the first pose; the smallest along a halved step), and each one's place in
// ascending order at this pose.
struct TrackedPose {
  fem::Pose pose;
  Vector frequencies_hz;   // modes, tracked order (the first pose's ascending order)
  Vector mac;              // modes
  std::vector<int> order;  // 0-based number of each tracked mode among this pose's modes
  // with ModeTrackingOptions::classify: each tracked mode's kind (mode_kind_name), tracked order
  std::vector<std::string> kinds;
};

struct ModeTracking {
  Eigen::Index rigid_modes = 0;  // the first rigid_modes are rigid at every pose (not paired)
  std::vector<TrackedPose> poses;
};

// The lowest options.modes modes of `structure` at each of `poses` (structure_at_pose, assemble,
// modal_analysis), the flexible ones paired pose to pose by MAC of the mass-normalized shapes
// over the DOFs the two poses share by name (all of them, unless a prismatic joint's re-placed
// bearing stations change the mesh: then the structure's nodes and the unmoved mesh nodes),
// scaled by mass_scaling with options.mass_scaled; ambiguous steps halved (options.ambiguous_mac,
// max_halvings). Throws InvalidArgument for an empty pose list, options out of range (modes < 1,
// extra_modes < 0, threshold or ambiguous_mac outside [0, 1], max_halvings outside [0, 20]), a
// bad pose (check_pose), a pose with another rigid-mode count or no DOF in common with the one
// before; NumericalError naming the mode and the two poses of the (halved) step when a mode's
// best pairing is below the threshold (steps too large for its shape to follow).
ModeTracking track_modes(const fem::Structure& structure, const std::vector<fem::Pose>& poses,
                         const ModeTrackingOptions& options = {});

}  // namespace quell
