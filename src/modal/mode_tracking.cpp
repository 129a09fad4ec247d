// Mode tracking across poses by the modal assurance criterion (Allemang & Brown, 1st IMAC 1982;
// the pairing of pair_modes, Kuhn's assignment): each pose's modes are paired with the previous
// pose's tracked shapes, a step halved (bisection in joint space) where a pairing is ambiguous.
#include "quell/modal/mode_tracking.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>
#include <string_view>
#include <unordered_map>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_assurance.hpp"
#include "quell/modal/mode_classification.hpp"

namespace quell {
namespace {

struct PoseModes {
  ModalSolution solution;
  std::vector<std::string> dofs;
  Vector scaling;                  // mass_scaling of the pose's model
  std::vector<std::string> kinds;  // with `classify`: each mode's kind, ascending
};

PoseModes modes_at(const fem::Structure& structure, const fem::Pose& pose, Eigen::Index modes,
                   bool classify) {
  const fem::FeModel fe = fem::assemble(fem::structure_at_pose(structure, pose));
  PoseModes p{modal_analysis(fe, {.modes = std::min(modes, fe.dofs.size())}), fe.dofs.names(),
              mass_scaling(fe)};
  if (classify)
    for (const ModeClass& c : classify_modes(fe, p.solution, vertical_axis(fe.dimension)))
      p.kinds.emplace_back(mode_kind_name(c));
  return p;
}

// The DOFs two poses share by name (every DOF of a structure whose meshes do not follow the pose;
// without the stations a prismatic joint re-places): their rows in a and in b, in a's order.
struct CommonDofs {
  std::vector<Eigen::Index> a, b;
};

CommonDofs common_dofs(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::unordered_map<std::string_view, Eigen::Index> in_b;
  for (std::size_t i = 0; i < b.size(); ++i) in_b.emplace(b[i], Eigen::Index(i));
  CommonDofs common;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (const auto it = in_b.find(a[i]); it != in_b.end()) {
      common.a.push_back(Eigen::Index(i));
      common.b.push_back(it->second);
    }
  return common;
}

// The midpoint of two poses in joint space (every variable either names; the others keep the
// structure's value).
fem::Pose midpoint(const fem::Structure& structure, const fem::Pose& a, const fem::Pose& b) {
  fem::Pose mid;
  for (std::size_t i = 0; i < structure.joint_variables.size(); ++i) {
    const std::string& name = structure.joint_variables[i].name;
    if (a.values.contains(name) || b.values.contains(name))
      mid.values[name] =
          0.5 * (fem::pose_value(structure, a, int(i)) + fem::pose_value(structure, b, int(i)));
  }
  return mid;
}

// The tracking's state between poses: the tracked shapes (n × modes, tracked order) over their
// pose's DOFs, and what a step needs to know.
struct Tracker {
  const fem::Structure& structure;
  const ModeTrackingOptions& options;
  Eigen::Index modes = 0, rigid = 0;
  Matrix shapes;
  std::vector<std::string> dofs;
};

// The step's pairing: per tracked flexible mode its candidate at the next pose (−1: none) and
// the MAC matrix (tracked flexible modes × candidates).
struct Pairing {
  Matrix mac;
  std::vector<int> pairs;
  double worst = 1.0;  // the smallest paired MAC (0 when a mode is unpaired)
};

Pairing pairing(const Tracker& t, const PoseModes& next, const fem::Pose& from,
                const fem::Pose& to) {
  const CommonDofs common = common_dofs(t.dofs, next.dofs);
  require(!common.a.empty() && next.solution.rigid_modes == t.rigid,
          "track_modes: pose {} gives other rigid modes or no DOF in common with pose {} ({} "
          "rigid, {} common DOFs; expected {} rigid)",
          fem::format_pose(t.structure, to), fem::format_pose(t.structure, from),
          next.solution.rigid_modes, common.a.size(), t.rigid);
  const Eigen::Index candidates = next.solution.omega.size() - t.rigid;
  const Vector weights = t.options.mass_scaled
                             ? Vector(next.scaling(common.b))
                             : Vector(Vector::Ones(Eigen::Index(common.b.size())));
  Pairing p;
  p.mac = modal_assurance(
      Matrix(weights.asDiagonal() * t.shapes.rightCols(t.modes - t.rigid)(common.a, Eigen::all)),
      Matrix(weights.asDiagonal() * next.solution.Z.rightCols(candidates)(common.b, Eigen::all)));
  p.pairs = pair_modes(p.mac, t.options.threshold);
  for (std::size_t j = 0; j < p.pairs.size(); ++j)
    p.worst = std::min(p.worst, p.pairs[j] < 0 ? 0.0 : p.mac(Eigen::Index(j), p.pairs[j]));
  return p;
}

// Tracks from pose `from` (the tracker's) to pose `to`, halving the step where the pairing is
// ambiguous (`halvings` done so far); the tracked pose at `to`.
TrackedPose advance(Tracker& t, const fem::Pose& from, const fem::Pose& to,
                    const TrackedPose& previous, int halvings) {
  const PoseModes next =
      modes_at(t.structure, to, t.modes + t.options.extra_modes, t.options.classify);
  const Pairing p = pairing(t, next, from, to);
  if (p.worst < std::max(t.options.ambiguous_mac, t.options.threshold) &&
      halvings < t.options.max_halvings) {
    const fem::Pose mid = midpoint(t.structure, from, to);
    const TrackedPose half = advance(t, from, mid, previous, halvings + 1);
    TrackedPose at = advance(t, mid, to, half, halvings + 1);
    at.pose = to;
    at.mac = at.mac.cwiseMin(half.mac);
    return at;
  }
  constexpr double to_hz = 1.0 / (2.0 * std::numbers::pi);
  TrackedPose at{to, Vector(t.modes), Vector::Ones(t.modes), previous.order};
  Matrix shapes(next.solution.Z.rows(), t.modes);
  for (Eigen::Index j = 0; j < t.modes; ++j) {
    const Eigen::Index r = t.rigid;
    const Eigen::Index i =
        j < r ? j : (p.pairs[std::size_t(j - r)] < 0 ? -1 : r + p.pairs[std::size_t(j - r)]);
    if (i < 0)
      throw NumericalError(fmt::format(
          "track_modes: mode {} ({:.6g} Hz at {}) has no mode with MAC >= {} at {} (best "
          "{:.3g}{}): take smaller steps between the poses",
          j + 1, previous.frequencies_hz(j), fem::format_pose(t.structure, from),
          t.options.threshold, fem::format_pose(t.structure, to), p.mac.row(j - r).maxCoeff(),
          halvings > 0 ? fmt::format(", the step halved {} times", halvings) : ""));
    at.frequencies_hz(j) = next.solution.omega(i) * to_hz;
    at.order[std::size_t(j)] = int(i);
    if (t.options.classify) at.kinds.push_back(next.kinds[std::size_t(i)]);
    if (j >= r) at.mac(j) = p.mac(j - r, i - r);
    shapes.col(j) = next.solution.Z.col(i);
  }
  t.shapes = std::move(shapes);
  t.dofs = next.dofs;
  return at;
}

}  // namespace

Vector mass_scaling(const fem::FeModel& fe) { return Vector(fe.M.diagonal()).cwiseSqrt(); }

ModeTracking track_modes(const fem::Structure& structure, const std::vector<fem::Pose>& poses,
                         const ModeTrackingOptions& options) {
  constexpr int kMaxHalvings = 20;
  require(!poses.empty(), "track_modes: expected at least one pose, got none");
  require(options.modes >= 1, "track_modes: modes must be >= 1, got {}", options.modes);
  require(options.extra_modes >= 0, "track_modes: extra_modes must be >= 0, got {}",
          options.extra_modes);
  require(options.threshold >= 0.0 && options.threshold <= 1.0,
          "track_modes: threshold must be in [0, 1], got {}", options.threshold);
  require(options.ambiguous_mac >= 0.0 && options.ambiguous_mac <= 1.0,
          "track_modes: ambiguous_mac must be in [0, 1], got {}", options.ambiguous_mac);
  require(options.max_halvings >= 0 && options.max_halvings <= kMaxHalvings,
          "track_modes: max_halvings must be in [0, {}], got {}", kMaxHalvings,
          options.max_halvings);
  const PoseModes first = modes_at(structure, poses.front(), options.modes, options.classify);
  const Eigen::Index modes = first.solution.omega.size();
  Tracker tracker{structure,        options,   modes, first.solution.rigid_modes,
                  first.solution.Z, first.dofs};
  ModeTracking tracking{.rigid_modes = tracker.rigid};
  std::vector<int> order;  // the first pose's: ascending
  for (int j = 0; j < int(modes); ++j) order.push_back(j);
  tracking.poses.push_back({poses.front(), first.solution.omega / (2.0 * std::numbers::pi),
                            Vector::Ones(modes), order, first.kinds});
  for (std::size_t k = 1; k < poses.size(); ++k)
    tracking.poses.push_back(advance(tracker, poses[k - 1], poses[k], tracking.poses.back(), 0));
  return tracking;
}

}  // namespace quell
