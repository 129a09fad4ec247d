// Modal plants on one modal basis across poses: the flexible modes paired pose to pose by the
// mass-scaled MAC (Allemang & Brown 1982; Kuhn 1955, pair_modes; mass_scaling) with their signs
// matched, the rigid-body basis
// rotated onto the previous pose's by orthogonal Procrustes (Schönemann 1966).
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

}  // namespace

std::vector<AlignedModalPlant> aligned_modal_plants(const fem::Structure& structure,
                                                    const std::vector<fem::Pose>& poses,
                                                    const std::vector<InputSpec>& inputs,
                                                    const std::vector<OutputSpec>& outputs,
                                                    const ModalDamping& damping,
                                                    const AlignedPlantOptions& options) {
  require(!poses.empty(), "aligned_modal_plants: expected at least one pose, got none");
  require(options.modes >= 1, "aligned_modal_plants: modes must be >= 1, got {}", options.modes);
  require(options.extra_modes >= 0, "aligned_modal_plants: extra_modes must be >= 0, got {}",
          options.extra_modes);
  require(options.threshold >= 0.0 && options.threshold <= 1.0,
          "aligned_modal_plants: threshold must be in [0, 1], got {}", options.threshold);
  const PoseModes first = modes_at(structure, poses.front(), options.modes);
  const Eigen::Index modes = first.solution.omega.size(), r = first.solution.rigid_modes;
  AlignedShapes aligned{first.solution.Z, {}};
  for (Eigen::Index j = 0; j < modes; ++j) aligned.order.push_back(j);
  std::vector<AlignedModalPlant> plants;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    std::optional<PoseModes> later;  // the first pose's model is used as it is, not copied
    const PoseModes& at =
        k == 0 ? first : later.emplace(modes_at(structure, poses[k], modes + options.extra_modes));
    if (k > 0) {
      require(at.fe.dofs.names() == first.fe.dofs.names() && at.solution.rigid_modes == r,
              "aligned_modal_plants: pose {} gives other DOFs or rigid modes than pose {} ({} "
              "DOFs, {} rigid; expected {}, {})",
              fem::format_pose(structure, poses[k]), fem::format_pose(structure, poses.front()),
              at.fe.dofs.size(), at.solution.rigid_modes, first.fe.dofs.size(), r);
      aligned =
          align(at.solution, aligned.Z, mass_scaling(at.fe), r, options.threshold,
                fem::format_pose(structure, poses[k - 1]), fem::format_pose(structure, poses[k]));
    }
    Vector omega(modes);
    for (Eigen::Index j = 0; j < modes; ++j)
      omega(j) = at.solution.omega(aligned.order[std::size_t(j)]);
    plants.push_back(
        {poses[k], aligned_plant(at, aligned, r, inputs, outputs, damping), std::move(omega), r});
  }
  return plants;
}

}  // namespace quell
