// Mode classification by element kinetic-energy fractions in local DOF families (the local
// frame element's mass matrix is block diagonal in axial, torsion and the two bending planes, so
// the families' energies add up to the element's); the elements' totals summed per part of the
// structure.
#include "quell/modal/mode_classification.hpp"

#include <algorithm>
#include <array>

#include "quell/base/error.hpp"

namespace quell {
namespace {

struct Family {
  std::vector<int> dofs;  // local DOFs
  int kind;               // 0 axial, 1 torsion, 2 bending along local y, 3 along local z
};

std::vector<Family> families(fem::Dimension d) {
  if (d == fem::Dimension::plane) return {{{0, 3}, 0}, {{1, 2, 4, 5}, 2}};
  return {{{0, 6}, 0}, {{3, 9}, 1}, {{1, 5, 7, 11}, 2}, {{2, 4, 8, 10}, 3}};
}

// Columns of the energy table (modes × (kPartColumn + parts)): the families' vertical, lateral,
// axial, torsional energies (0–3), the energy along and across the structure's lateral axis (by
// the plane of motion), then the energy in each part.
constexpr Eigen::Index kAlongLateral = 4, kAcrossLateral = 5, kPartColumn = 6;

// Adds the element's kinetic energy of every mode to `energy`, its total to the column of `part`
// (part ≥ 0). `lateral` is the structure's lateral axis (zero: none).
void add_element_energy(const fem::FeModel& fe, const fem::FeElement& e, const Eigen::MatrixXd& Z,
                        const Eigen::Vector3d& up, const Eigen::Vector3d& lateral, int part,
                        Eigen::MatrixXd& energy) {
  Eigen::MatrixXd z(Eigen::Index(e.dofs.size()), Z.cols());
  for (std::size_t i = 0; i < e.dofs.size(); ++i) z.row(Eigen::Index(i)) = Z.row(e.dofs[i]);
  const Eigen::MatrixXd u = fem::element_rotation(e, fe.dimension) * e.gather * z;
  const Eigen::MatrixXd M = fem::local_element_matrices(e, fe.dimension).M;
  const Eigen::Vector3d x = e.frame.row(0).transpose();
  for (const Family& f : families(fe.dimension)) {
    Eigen::MatrixXd Mf(Eigen::Index(f.dofs.size()), Eigen::Index(f.dofs.size()));
    Eigen::MatrixXd uf(Eigen::Index(f.dofs.size()), u.cols());
    for (std::size_t i = 0; i < f.dofs.size(); ++i) {
      uf.row(Eigen::Index(i)) = u.row(f.dofs[i]);
      for (std::size_t j = 0; j < f.dofs.size(); ++j)
        Mf(Eigen::Index(i), Eigen::Index(j)) = M(f.dofs[i], f.dofs[j]);
    }
    const Eigen::VectorXd t = (uf.array() * (Mf * uf).array()).colwise().sum().transpose();
    if (part >= 0) energy.col(kPartColumn + part) += t;
    // The family's motion: axial along x, bending along its deflection (local y or z); torsion
    // moves the section's points across x, half along each transverse axis.
    const double c = f.kind == 1
                         ? 0.5 * (1.0 - std::pow(x.dot(lateral), 2))
                         : std::pow(e.frame.row(f.kind == 0 ? 0 : f.kind - 1).dot(lateral), 2);
    energy.col(kAlongLateral) += c * t;
    energy.col(kAcrossLateral) += (1.0 - c) * t;
    if (f.kind < 2) {
      energy.col(2 + f.kind) += t;
      continue;
    }
    const Eigen::Vector3d deflection = e.frame.row(f.kind == 2 ? 1 : 2).transpose();
    const double c2 = std::pow(deflection.dot(up), 2);
    energy.col(0) += c2 * t;
    energy.col(1) += (1.0 - c2) * t;
  }
}

}  // namespace

std::vector<ModeClass> classify_modes(const fem::FeModel& fe, const ModalSolution& solution,
                                      const Eigen::Vector3d& vertical) {
  require(solution.Z.rows() == fe.dofs.size() && solution.omega.size() == solution.Z.cols(),
          "classify_modes: the solution has {} rows and {} frequencies for {} modes, the model {} "
          "DOFs",
          solution.Z.rows(), solution.omega.size(), solution.Z.cols(), fe.dofs.size());
  require(vertical.norm() > 0.0, "classify_modes: the vertical direction must be non-zero");
  const Eigen::Vector3d up = vertical.normalized();
  std::vector<std::string> parts;  // the distinct parts, in link order
  std::vector<int> link_part;      // per link: its index in parts (−1: none)
  for (const fem::Link& link : fe.dofs.structure().links) {
    const auto it = std::find(parts.begin(), parts.end(), link.part);
    link_part.push_back(link.part.empty() ? -1 : int(it - parts.begin()));
    if (!link.part.empty() && it == parts.end()) parts.push_back(link.part);
  }
  const Eigen::Vector3d lateral = fe.dofs.structure().lateral_axis;
  Eigen::MatrixXd energy =
      Eigen::MatrixXd::Zero(solution.Z.cols(), kPartColumn + Eigen::Index(parts.size()));
  for (const fem::FeElement& e : fe.elements)
    add_element_energy(fe, e, solution.Z, up, lateral, link_part[std::size_t(e.link)], energy);
  std::vector<ModeClass> out(std::size_t(solution.Z.cols()));
  for (Eigen::Index k = 0; k < energy.rows(); ++k) {
    const double total = energy.row(k).head<4>().sum();
    const Eigen::RowVector4d f = energy.row(k).head<4>() / total;
    ModeClass& c = out[std::size_t(k)];
    c.energy = {f[0], f[1], f[2], f[3]};
    Eigen::Index largest = 0;
    f.maxCoeff(&largest);
    c.kind = ModeKind(1 + largest);
    if (lateral.squaredNorm() > 0.0)
      c.kind = energy(k, kAlongLateral) > energy(k, kAcrossLateral) ? ModeKind::lateral
                                                                    : ModeKind::vertical;
    if (!parts.empty()) {
      // The share of the mode's whole kinetic energy, lumped masses included.
      const double whole = solution.Z.col(k).dot(fe.M * solution.Z.col(k));
      Eigen::Index p = 0;
      c.part_share = energy.row(k).tail(Eigen::Index(parts.size())).maxCoeff(&p) / whole;
      c.part = parts[std::size_t(p)];
      if (c.part_share > kPartEnergyShare) c.kind = ModeKind::part;
    }
    if (solution.omega[k] == 0.0) c.kind = ModeKind::rigid;
  }
  return out;
}

Eigen::Vector3d vertical_axis(fem::Dimension dimension) {
  return dimension == fem::Dimension::plane ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
}

std::string_view mode_kind_name(ModeKind kind) {
  static constexpr std::array<std::string_view, 6> names{"rigid", "vertical",  "lateral",
                                                         "axial", "torsional", "part"};
  return names[std::size_t(kind)];
}

std::string_view mode_kind_name(const ModeClass& c) {
  return c.kind == ModeKind::part ? std::string_view(c.part) : mode_kind_name(c.kind);
}

}  // namespace quell
