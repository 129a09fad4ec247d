// Participation factors Γ_d = Zᵀ M r_d of base excitation in direction d (Chopra, Dynamics of
// Structures, 4th ed., eqs. 13.1.3 and 13.2.3), r_d the rigid translation of every mesh node.
#include "quell/modal/participation.hpp"

#include <algorithm>
#include <set>

#include "quell/base/error.hpp"

namespace quell {
namespace {

bool is_translation(fem::Component c) { return int(c) < 3; }

}  // namespace

std::vector<fem::Component> base_directions(const fem::FeModel& fe) {
  std::vector<fem::Component> directions;
  for (const fem::Component c : fem::node_components(fe.dimension)) {
    const auto& supports = fe.dofs.structure().supports;
    if (is_translation(c) && std::any_of(supports.begin(), supports.end(),
                                         [&](const auto& s) { return s.fixed[std::size_t(c)]; }))
      directions.push_back(c);
  }
  return directions;
}

Eigen::VectorXd rigid_translation(const fem::FeModel& fe, fem::Component direction) {
  const auto components = fem::node_components(fe.dimension);
  require(is_translation(direction) &&
              std::find(components.begin(), components.end(), direction) != components.end(),
          "rigid_translation: direction: expected a translation of the structure's nodes, got {}",
          fem::component_name(direction));
  std::set<int> nodes;  // every mesh node once (links share their end nodes)
  for (std::size_t link = 0; link < fe.dofs.structure().links.size(); ++link)
    for (const int node : fe.dofs.link_nodes(int(link))) nodes.insert(node);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(fe.dofs.size());
  for (const int node : nodes)
    for (const auto& [raw, coefficient] : fe.dofs.raw_functional(node, -1, 0, direction))
      if (const int free = fe.dofs.free_index(raw); free >= 0) r[free] = coefficient;
  return r;
}

Eigen::VectorXd base_inertia_load(const fem::FeModel& fe, fem::Component direction) {
  const Eigen::VectorXd r = rigid_translation(fe, direction);
  Eigen::VectorXd load = fe.M * r;
  const Eigen::Index per_end = fe.dimension == fem::Dimension::plane ? 3 : 6;
  for (const fem::FeElement& e : fe.elements) {
    Eigen::VectorXd element_r = Eigen::VectorXd::Zero(e.gather.rows());  // both ends translate
    element_r[Eigen::Index(direction)] = element_r[per_end + Eigen::Index(direction)] = 1.0;
    Eigen::VectorXd free_r(Eigen::Index(e.dofs.size()));
    for (std::size_t i = 0; i < e.dofs.size(); ++i) free_r[Eigen::Index(i)] = r[e.dofs[i]];
    const Eigen::VectorXd support_motion = element_r - e.gather * free_r;  // 0 off supports
    if (support_motion.isZero(0.0)) continue;
    const Eigen::VectorXd coupling =
        e.gather.transpose() * (fem::global_element_matrices(e, fe.dimension).M * support_motion);
    for (std::size_t i = 0; i < e.dofs.size(); ++i) load[e.dofs[i]] += coupling[Eigen::Index(i)];
  }
  return load;
}

std::map<std::string, Eigen::RowVectorXd> participation_factors(const fem::FeModel& fe,
                                                                const ModalSolution& solution) {
  require(solution.Z.rows() == fe.dofs.size(),
          "participation_factors: mode shapes: expected {} rows (the free DOFs), got {}",
          fe.dofs.size(), solution.Z.rows());
  std::map<std::string, Eigen::RowVectorXd> factors;
  for (const fem::Component d : base_directions(fe)) {
    const Eigen::VectorXd Mr = base_inertia_load(fe, d);
    factors.emplace(std::string(fem::component_name(d)), (solution.Z.transpose() * Mr).transpose());
  }
  return factors;
}

ModalModel with_participation(ModalModel model, const fem::FeModel& fe,
                              const ModalSolution& solution) {
  require(model.modes() == solution.omega.size(),
          "with_participation: expected a model of the solution's {} modes, got {}",
          solution.omega.size(), model.modes());
  for (auto& [direction, gamma] : participation_factors(fe, solution))
    model = model.with_participation(direction, std::move(gamma));
  return model;
}

}  // namespace quell
