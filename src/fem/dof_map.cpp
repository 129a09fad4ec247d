// DOF addresses (`tip:uy`, `link1@L/6:rz`) resolved to functionals over the free DOFs. At a
// released link end the rotation is (I − a·aᵀ)·r_node + a·θ_link for hinge axis a (in a plane:
// θ_link), the double node of the nodal hinge assembly.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fem/mesh.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"

namespace quell::fem {
int DofMap::mesh_node(const PointRef& p, std::string_view address) const {
  if (p.node >= 0) return p.node;
  const std::vector<double>& f = link_fractions_[std::size_t(p.link)];
  const auto it = std::min_element(f.begin(), f.end(), [&](double x, double y) {
    return std::abs(x - p.fraction) < std::abs(y - p.fraction);
  });
  require(std::abs(*it - p.fraction) <= kStationTolerance,
          "{}: station {} of link '{}' is not a mesh node; declare it under `points:` in the "
          "structure file",
          address, p.fraction, structure_.links[std::size_t(p.link)].name);
  return link_nodes_[std::size_t(p.link)][std::size_t(it - f.begin())];
}

int DofMap::raw_terms(int node, int link, int end, Component c, RawTerms& terms) const {
  const Dimension d = structure_.dimension;
  const int slot = component_slot(d, c);
  const int hinge = link >= 0 ? hinge_dof_[std::size_t(link)][std::size_t(end)] : -1;
  if (hinge < 0 || int(c) < 3) {
    terms[0] = {node * node_dofs_ + slot, 1.0};
    return 1;
  }
  if (d == Dimension::plane) {
    terms[0] = {hinge, 1.0};
    return 1;
  }
  const Eigen::Vector3d& a = hinge_axis_[std::size_t(link)];
  const int i = int(c) - 3;
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    const double coefficient = (i == k ? 1.0 : 0.0) - a[i] * a[k];
    if (coefficient != 0.0) terms[std::size_t(count++)] = {node * node_dofs_ + 3 + k, coefficient};
  }
  if (a[i] != 0.0) terms[std::size_t(count++)] = {hinge, a[i]};
  return count;
}

DofMap::RawFunctional DofMap::raw_functional(int node, int link, int end, Component c) const {
  RawTerms terms;
  const int count = raw_terms(node, link, end, c, terms);
  return {terms.begin(), terms.begin() + count};
}

DofMap::RawFunctional DofMap::raw_functional(const PointRef& p, Component c) const {
  return raw_functional(p, c, "point");
}

DofMap::RawFunctional DofMap::raw_functional(const PointRef& p, Component c,
                                             std::string_view address) const {
  require(component_slot(structure_.dimension, c) >= 0,
          "{}: DOF component {} does not exist in a plane structure", address, component_name(c));
  const int node = mesh_node(p, address);
  const bool link_end = p.link >= 0 && p.node >= 0;
  return raw_functional(node, link_end ? p.link : -1, p.fraction == 0.0 ? 0 : 1, c);
}

Eigen::SparseVector<double> DofMap::to_free(const RawFunctional& f) const {
  Eigen::SparseVector<double> v(size());
  for (const auto& [raw, coefficient] : f)
    if (const int i = free_[std::size_t(raw)]; i >= 0) v.coeffRef(i) += coefficient;
  return v;
}

Eigen::SparseVector<double> DofMap::functional(const DofAddress& address) const {
  return to_free(raw_functional(address.at, address.component));
}

Eigen::SparseVector<double> DofMap::functional(std::string_view address) const {
  const DofAddress a = parse_dof_address(structure_, address);
  return to_free(raw_functional(a.at, a.component, address));
}

}  // namespace quell::fem
