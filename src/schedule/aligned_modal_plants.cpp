// Modal plants on one modal basis across poses: the flexible modes paired pose to pose by the
// mass-scaled MAC (Allemang & Brown 1982; Kuhn 1955, pair_modes; mass_scaling) with their signs
// matched, the rigid-body basis rotated onto the previous pose's by orthogonal Procrustes
// (Schönemann 1966); over a grid, along a spanning tree of it, the other neighbours checked.
#include "quell/schedule/aligned_modal_plants.hpp"

#include <fmt/format.h>

#include <Eigen/SVD>
#include <algorithm>
#include <numeric>
#include <optional>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_assurance.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/modal/mode_tracking.hpp"
#include "quell/modal/participation.hpp"

namespace quell {
namespace {

struct PoseModes {
  fem::FeModel fe;
  ModalSolution solution;
};

PoseModes modes_at(const fem::Structure& structure, const fem::Pose& pose, Eigen::Index modes) {
  fem::FeModel fe = fem::assemble(fem::structure_at_pose(structure, pose));
  ModalSolution solution = modal_analysis(fe, {.modes = std::min(modes, fe.dofs.size())});
  return {std::move(fe), std::move(solution)};
}

// The DOF addresses the specs read, each once (a base acceleration reads none).
std::vector<std::string> spec_dofs(const std::vector<InputSpec>& inputs,
                                   const std::vector<OutputSpec>& outputs) {
  std::vector<std::string> names;
  const auto add = [&](const std::string& dof) {
    if (std::find(names.begin(), names.end(), dof) == names.end()) names.push_back(dof);
  };
  for (const InputSpec& in : inputs)
    if (in.kind != InputKind::base_acceleration)
      for (const std::string& dof : in.dofs) add(dof);
  for (const OutputSpec& out : outputs) add(out.dof);
  return names;
}

// The orthogonal Q (r×r) that brings `current`'s columns closest to `previous`'s,
// min ‖current·Q − previous‖_F: Q = U Vᵀ for currentᵀ·previous = U Σ Vᵀ (Schönemann 1966).
Matrix procrustes_rotation(const Matrix& current, const Matrix& previous) {
  const Eigen::JacobiSVD<Matrix> svd(current.transpose() * previous,
                                     Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

// The modes of `at` aligned with the shapes `previous` (n × modes, r rigid first): the shapes and
// each aligned mode's number among `at`'s ascending modes (rigid: its own number).
struct AlignedShapes {
  Matrix Z;
  std::vector<Eigen::Index> order;
};

AlignedShapes align(const ModalSolution& at, const Matrix& previous, const Vector& weights,
                    Eigen::Index r, double threshold, const std::string& from,
                    const std::string& to) {
  const Eigen::Index modes = previous.cols(), candidates = at.omega.size() - r;
  AlignedShapes aligned{Matrix(previous.rows(), modes), {}};
  if (r > 0)
    aligned.Z.leftCols(r) =
        at.Z.leftCols(r) * procrustes_rotation(at.Z.leftCols(r), previous.leftCols(r));
  for (Eigen::Index j = 0; j < r; ++j) aligned.order.push_back(j);
  const Matrix mac = modal_assurance(Matrix(weights.asDiagonal() * previous.rightCols(modes - r)),
                                     Matrix(weights.asDiagonal() * at.Z.middleCols(r, candidates)));
  const std::vector<int> pairs = pair_modes(mac, threshold);
  for (Eigen::Index j = r; j < modes; ++j) {
    const int paired = pairs[std::size_t(j - r)];
    if (paired < 0)
      throw NumericalError(fmt::format(
          "aligned_modal_plants: mode {} at {} has no mode with MAC >= {} at {} (best {:.3g}): "
          "take smaller steps between the poses",
          j + 1, from, threshold, to, mac.row(j - r).maxCoeff()));
    const Eigen::Index i = r + paired;
    const double sign =
        previous.col(j).dot(weights.cwiseAbs2().asDiagonal() * at.Z.col(i)) < 0.0 ? -1.0 : 1.0;
    aligned.Z.col(j) = sign * at.Z.col(i);
    aligned.order.push_back(i);
  }
  return aligned;
}

// The plant of the aligned modes: built in their ascending order (ModalModel's), its mode blocks
// [q, q̇] then put in the aligned order (the trailing base-motion states kept last).
StateSpace aligned_plant(const PoseModes& at, const AlignedShapes& aligned, Eigen::Index r,
                         const std::vector<InputSpec>& inputs,
                         const std::vector<OutputSpec>& outputs, const ModalDamping& damping) {
  const Eigen::Index modes = aligned.Z.cols();
  std::vector<Eigen::Index> by_frequency(static_cast<std::size_t>(modes));
  std::iota(by_frequency.begin(), by_frequency.end(), Eigen::Index{0});
  std::stable_sort(by_frequency.begin() + r, by_frequency.end(),
                   [&](Eigen::Index a, Eigen::Index b) {
                     return aligned.order[std::size_t(a)] < aligned.order[std::size_t(b)];
                   });
  ModalSolution sorted{
      .omega = Vector(modes), .Z = Matrix(aligned.Z.rows(), modes), .rigid_modes = r};
  std::vector<Eigen::Index> position(static_cast<std::size_t>(modes));
  for (Eigen::Index p = 0; p < modes; ++p) {
    const Eigen::Index j = by_frequency[std::size_t(p)];
    sorted.omega(p) = at.solution.omega(aligned.order[std::size_t(j)]);
    sorted.Z.col(p) = aligned.Z.col(j);
    position[std::size_t(j)] = p;
  }
  const ModalModel model = with_participation(
      modal_model(sorted, at.fe.dofs, spec_dofs(inputs, outputs)), at.fe, sorted);
  const StateSpace sys = modal_state_space(model, inputs, outputs, damping).sys;
  std::vector<Eigen::Index> states;
  for (Eigen::Index j = 0; j < modes; ++j) {
    states.push_back(2 * position[std::size_t(j)]);
    states.push_back(2 * position[std::size_t(j)] + 1);
  }
  for (Eigen::Index s = 2 * modes; s < sys.nx(); ++s) states.push_back(s);
  std::vector<std::string> names;
  for (const Eigen::Index s : states) names.push_back(sys.state_names()[std::size_t(s)]);
  return StateSpace(sys.A()(states, states), sys.B()(states, Eigen::all),
                    sys.C()(Eigen::all, states), sys.D(), sys.Ts())
      .with_signals_of(sys)
      .with_state_names(std::move(names));
}

void check_options(const AlignedPlantOptions& options) {
  require(options.modes >= 1, "aligned_modal_plants: modes must be >= 1, got {}", options.modes);
  require(options.extra_modes >= 0, "aligned_modal_plants: extra_modes must be >= 0, got {}",
          options.extra_modes);
  require(options.threshold >= 0.0 && options.threshold <= 1.0,
          "aligned_modal_plants: threshold must be in [0, 1], got {}", options.threshold);
}

// A pose's aligned shapes and the mass scaling of its DOFs (for the checks off the tree).
struct AlignedPose {
  Matrix Z;
  Vector weights;
};

// The plants at `poses`, pose k > 0 aligned with pose parent[k] < k.
std::vector<AlignedModalPlant> aligned_on_tree(
    const fem::Structure& structure, const std::vector<fem::Pose>& poses,
    const std::vector<std::size_t>& parent, const std::vector<InputSpec>& inputs,
    const std::vector<OutputSpec>& outputs, const ModalDamping& damping,
    const AlignedPlantOptions& options, std::vector<AlignedPose>& shapes) {
  require(!poses.empty(), "aligned_modal_plants: expected at least one pose, got none");
  check_options(options);
  const PoseModes first = modes_at(structure, poses.front(), options.modes);
  const Eigen::Index modes = first.solution.omega.size(), r = first.solution.rigid_modes;
  std::vector<AlignedModalPlant> plants;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    std::optional<PoseModes> later;  // the first pose's model is used as it is, not copied
    const PoseModes& at =
        k == 0 ? first : later.emplace(modes_at(structure, poses[k], modes + options.extra_modes));
    require(at.fe.dofs.names() == first.fe.dofs.names() && at.solution.rigid_modes == r,
            "aligned_modal_plants: pose {} gives other DOFs or rigid modes than pose {} ({} "
            "DOFs, {} rigid; expected {}, {})",
            fem::format_pose(structure, poses[k]), fem::format_pose(structure, poses.front()),
            at.fe.dofs.size(), at.solution.rigid_modes, first.fe.dofs.size(), r);
    AlignedShapes aligned =
        k == 0 ? AlignedShapes{first.solution.Z, {}}
               : align(at.solution, shapes[parent[k]].Z, mass_scaling(at.fe), r, options.threshold,
                       fem::format_pose(structure, poses[parent[k]]),
                       fem::format_pose(structure, poses[k]));
    if (k == 0)
      for (Eigen::Index j = 0; j < modes; ++j) aligned.order.push_back(j);
    Vector omega(modes);
    for (Eigen::Index j = 0; j < modes; ++j)
      omega(j) = at.solution.omega(aligned.order[std::size_t(j)]);
    plants.push_back(
        {poses[k], aligned_plant(at, aligned, r, inputs, outputs, damping), std::move(omega), r});
    shapes.push_back({std::move(aligned.Z), mass_scaling(at.fe)});
  }
  return plants;
}

// Throws NumericalError unless the aligned flexible modes of `a` and `b` pair one to one as they
// are numbered (the mass-scaled MAC's assignment, above the threshold) with positive products.
void check_same_basis(const AlignedPose& a, const AlignedPose& b, Eigen::Index r, double threshold,
                      const std::string& from, const std::string& to) {
  const Eigen::Index modes = a.Z.cols();
  const Matrix mac = modal_assurance(Matrix(b.weights.asDiagonal() * a.Z.rightCols(modes - r)),
                                     Matrix(b.weights.asDiagonal() * b.Z.rightCols(modes - r)));
  const std::vector<int> pairs = pair_modes(mac, threshold);
  for (Eigen::Index j = r; j < modes; ++j) {
    const double product = a.Z.col(j).dot(b.weights.cwiseAbs2().asDiagonal() * b.Z.col(j));
    if (pairs[std::size_t(j - r)] != int(j - r) || product <= 0.0)
      throw NumericalError(
          fmt::format("aligned_modal_plants: mode {} at {} and at {} (neighbours on the grid, "
                      "aligned along different lines) are not the same shape (MAC {:.3g}, sign "
                      "{}): take a finer grid",
                      j + 1, from, to, mac(j - r, j - r), product > 0.0 ? "matched" : "opposite"));
  }
}

}  // namespace

std::vector<AlignedModalPlant> aligned_modal_plants(const fem::Structure& structure,
                                                    const std::vector<fem::Pose>& poses,
                                                    const std::vector<InputSpec>& inputs,
                                                    const std::vector<OutputSpec>& outputs,
                                                    const ModalDamping& damping,
                                                    const AlignedPlantOptions& options) {
  std::vector<std::size_t> previous(poses.size(), 0);
  for (std::size_t k = 1; k < poses.size(); ++k) previous[k] = k - 1;
  std::vector<AlignedPose> shapes;
  return aligned_on_tree(structure, poses, previous, inputs, outputs, damping, options, shapes);
}

std::vector<AlignedModalPlant> aligned_modal_plants(const fem::Structure& structure,
                                                    const ScheduleGrid& grid, const fem::Pose& base,
                                                    const std::vector<InputSpec>& inputs,
                                                    const std::vector<OutputSpec>& outputs,
                                                    const ModalDamping& damping,
                                                    const AlignedPlantOptions& options) {
  check_grid(grid);
  const std::size_t n = grid_points(grid), d = grid.variables.size();
  // the stride of each variable's index in the point numbering (the last variable's is 1)
  std::vector<std::size_t> stride(d, 1);
  for (std::size_t k = d - 1; k-- > 0;) stride[k] = stride[k + 1] * grid.values[k + 1].size();
  std::vector<fem::Pose> poses;
  std::vector<std::size_t> parent(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    fem::Pose pose = base;
    const std::vector<double> values = grid_point(grid, p);
    for (std::size_t k = 0; k < d; ++k) pose.values[grid.variables[k]] = values[k];
    poses.push_back(std::move(pose));
    for (std::size_t k = d; k-- > 0;)
      if ((p / stride[k]) % grid.values[k].size() > 0) {
        parent[p] = p - stride[k];
        break;
      }
  }
  std::vector<AlignedPose> shapes;
  std::vector<AlignedModalPlant> plants =
      aligned_on_tree(structure, poses, parent, inputs, outputs, damping, options, shapes);
  const Eigen::Index r = plants.front().rigid_modes;
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t k = 0; k < d; ++k)
      if ((p / stride[k]) % grid.values[k].size() > 0 && p - stride[k] != parent[p])
        check_same_basis(shapes[p - stride[k]], shapes[p], r, options.threshold,
                         fem::format_pose(structure, poses[p - stride[k]]),
                         fem::format_pose(structure, poses[p]));
  return plants;
}

}  // namespace quell
