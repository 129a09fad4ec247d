// Mode tracking across poses by the modal assurance criterion (Allemang & Brown, 1st IMAC 1982;
// the pairing of pair_modes, Kuhn's assignment): each pose's modes are paired with the previous
// pose's tracked shapes.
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

namespace quell {
namespace {

struct PoseModes {
  ModalSolution solution;
  std::vector<std::string> dofs;
  Vector scaling;  // mass_scaling of the pose's model
};

PoseModes modes_at(const fem::Structure& structure, const fem::Pose& pose, Eigen::Index modes) {
  const fem::FeModel fe = fem::assemble(fem::structure_at_pose(structure, pose));
  return {modal_analysis(fe, {.modes = std::min(modes, fe.dofs.size())}), fe.dofs.names(),
          mass_scaling(fe)};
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

}  // namespace

Vector mass_scaling(const fem::FeModel& fe) { return Vector(fe.M.diagonal()).cwiseSqrt(); }

ModeTracking track_modes(const fem::Structure& structure, const std::vector<fem::Pose>& poses,
                         const ModeTrackingOptions& options) {
  require(!poses.empty(), "track_modes: expected at least one pose, got none");
  require(options.modes >= 1, "track_modes: modes must be >= 1, got {}", options.modes);
  require(options.extra_modes >= 0, "track_modes: extra_modes must be >= 0, got {}",
          options.extra_modes);
  require(options.threshold >= 0.0 && options.threshold <= 1.0,
          "track_modes: threshold must be in [0, 1], got {}", options.threshold);
  const double to_hz = 1.0 / (2.0 * std::numbers::pi);
  PoseModes first = modes_at(structure, poses.front(), options.modes);
  const Eigen::Index modes = first.solution.omega.size(), r = first.solution.rigid_modes;
  ModeTracking tracking{.rigid_modes = r};
  std::vector<int> order;  // the first pose's: ascending
  for (int j = 0; j < int(modes); ++j) order.push_back(j);
  tracking.poses.push_back(
      {poses.front(), first.solution.omega * to_hz, Vector::Ones(modes), order});
  Matrix tracked = first.solution.Z;  // n × modes, tracked order, over tracked_dofs
  std::vector<std::string> tracked_dofs = first.dofs;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const PoseModes next = modes_at(structure, poses[k], modes + options.extra_modes);
    const CommonDofs common = common_dofs(tracked_dofs, next.dofs);
    require(!common.a.empty() && next.solution.rigid_modes == r,
            "track_modes: pose {} gives other rigid modes or no DOF in common with pose {} ({} "
            "rigid, {} common DOFs; expected {} rigid)",
            fem::format_pose(structure, poses[k]), fem::format_pose(structure, poses[k - 1]),
            next.solution.rigid_modes, common.a.size(), r);
    const Eigen::Index candidates = next.solution.omega.size() - r;
    const Vector weights = options.mass_scaled
                               ? Vector(next.scaling(common.b))
                               : Vector(Vector::Ones(Eigen::Index(common.b.size())));
    const Matrix mac = modal_assurance(
        Matrix(weights.asDiagonal() * tracked.rightCols(modes - r)(common.a, Eigen::all)),
        Matrix(weights.asDiagonal() * next.solution.Z.rightCols(candidates)(common.b, Eigen::all)));
    const std::vector<int> pairs = pair_modes(mac, options.threshold);
    TrackedPose at{poses[k], Vector(modes), Vector::Ones(modes), order};
    Matrix shapes(next.solution.Z.rows(), modes);
    for (Eigen::Index j = 0; j < modes; ++j) {
      const Eigen::Index i =
          j < r ? j : (pairs[std::size_t(j - r)] < 0 ? -1 : r + pairs[std::size_t(j - r)]);
      if (i < 0)
        throw NumericalError(fmt::format(
            "track_modes: mode {} ({:.6g} Hz at {}) has no mode with MAC >= {} at {} (best "
            "{:.3g}): take smaller steps between the poses",
            j + 1, tracking.poses.back().frequencies_hz(j),
            fem::format_pose(structure, poses[k - 1]), options.threshold,
            fem::format_pose(structure, poses[k]), mac.row(j - r).maxCoeff()));
      at.frequencies_hz(j) = next.solution.omega(i) * to_hz;
      at.order[std::size_t(j)] = int(i);
      if (j >= r) at.mac(j) = mac(j - r, i - r);
      shapes.col(j) = next.solution.Z.col(i);
    }
    tracking.poses.push_back(std::move(at));
    tracked = std::move(shapes);
    tracked_dofs = next.dofs;
  }
  return tracking;
}

}  // namespace quell
