// Mesh and DOF numbering of a structure, with a double node at each revolute joint (shared
// translations, the released links' own rotations; thesis section 3.2, issue 3's nodal
// assembly).
#include "fem/mesh.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

#include "fem/prismatic_joint.hpp"
#include "quell/base/run_tasks.hpp"

namespace quell::fem {
namespace {

std::string hinge_dof_name(const Link& l, int end, const Eigen::Vector3d& axis, Dimension d) {
  const char* at = end == 0 ? "0" : "L";
  if (d == Dimension::plane) return fmt::format("{}@{}:rz", l.name, at);
  Eigen::Index k = 0;
  axis.cwiseAbs().maxCoeff(&k);
  if (std::abs(axis[k]) == 1.0) return fmt::format("{}@{}:r{}", l.name, at, "xyz"[k]);
  return fmt::format("{}@{}:raxis", l.name, at);
}

// `link@{:.9g}L`: a mesh node inside a link. std::to_chars gives printf's %.9g (as fmt does,
// checked on every i/e, e ≤ 2000, and 10⁶ random fractions) at a tenth of fmt's cost.
std::string station_name(std::string_view link, double fraction) {
  std::array<char, 32> digits;
  const auto end = std::to_chars(digits.data(), digits.data() + digits.size(), fraction,
                                 std::chars_format::general, 9)
                       .ptr;
  std::string name;
  name.reserve(link.size() + std::size_t(end - digits.data()) + 2);
  return name.append(link).append(1, '@').append(digits.data(), end).append(1, 'L');
}

}  // namespace

Eigen::Matrix3d link_frame(const Structure& s, const Link& link) {
  const Eigen::Vector3d x =
      (s.nodes[std::size_t(link.to)].position - s.nodes[std::size_t(link.from)].position)
          .normalized();
  const Eigen::Vector3d up = s.dimension == Dimension::plane ? Eigen::Vector3d::UnitZ() : link.up;
  const Eigen::Vector3d z = (up - up.dot(x) * x).normalized();
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = z.cross(x);
  R.row(2) = z;
  return R;
}

int component_slot(Dimension d, Component c) {
  if (d == Dimension::space) return int(c);
  switch (c) {
    case Component::ux:
      return 0;
    case Component::uy:
      return 1;
    case Component::rz:
      return 2;
    default:
      return -1;
  }
}

Mesh MeshBuilder::build(const Structure& s, int threads) {
  Mesh mesh;
  DofMap& map = mesh.dofs;
  map.structure_ = s;
  map.node_dofs_ = s.dimension == Dimension::plane ? 3 : 6;
  for (std::size_t l = 0; l < s.links.size(); ++l)
    map.link_fractions_.push_back(link_mesh_with_bearings(s, int(l)));
  std::size_t mesh_nodes = s.nodes.size();
  for (const std::vector<double>& f : map.link_fractions_) mesh_nodes += f.size() - 2;
  mesh.position.reserve(mesh_nodes);
  mesh.owner.reserve(mesh_nodes);
  std::vector<std::string> node_names;
  node_names.reserve(mesh_nodes);
  for (const Node& n : s.nodes) {
    mesh.position.push_back(n.position);
    mesh.owner.push_back(-1);
    node_names.push_back(n.name);
  }
  for (std::size_t l = 0; l < s.links.size(); ++l) {
    const Link& link = s.links[l];
    const Eigen::Vector3d a = s.nodes[std::size_t(link.from)].position;
    const Eigen::Vector3d b = s.nodes[std::size_t(link.to)].position;
    const std::vector<double>& fractions = map.link_fractions_[l];
    std::vector<int> nodes{link.from};
    for (std::size_t i = 1; i + 1 < fractions.size(); ++i) {
      nodes.push_back(int(mesh.position.size()));
      mesh.position.push_back(a + fractions[i] * (b - a));
      mesh.owner.push_back(int(l));
      node_names.push_back(station_name(link.name, fractions[i]));
    }
    nodes.push_back(link.to);
    map.link_nodes_.push_back(std::move(nodes));
  }
  const int nd = map.node_dofs_;
  const int node_raw = int(mesh.position.size()) * nd;
  int raw = node_raw;
  std::vector<std::string> hinge_names;
  map.hinge_dof_.assign(s.links.size(), {-1, -1});
  map.hinge_axis_.assign(s.links.size(), Eigen::Vector3d::UnitZ());
  for (const Joint& j : s.joints)
    for (int l : j.released) {
      const Link& link = s.links[std::size_t(l)];
      const int end = link.from == j.node ? 0 : 1;
      map.hinge_dof_[std::size_t(l)][std::size_t(end)] = raw++;
      map.hinge_axis_[std::size_t(l)] = j.axis;
      hinge_names.push_back(hinge_dof_name(link, end, j.axis, s.dimension));
    }
  mesh.raw_size = raw;

  const std::vector<Component> comps = node_components(s.dimension);
  std::vector<bool> fixed(std::size_t(raw), false);
  for (const Support& sup : s.supports) {
    const int node = map.mesh_node(sup.at, "support");
    for (Component c : comps)
      if (sup.fixed[std::size_t(c)])
        fixed[std::size_t(node * nd + component_slot(s.dimension, c))] = true;
  }
  map.free_.assign(std::size_t(raw), -1);
  int free = 0;
  for (int r = 0; r < raw; ++r)
    if (!fixed[std::size_t(r)]) map.free_[std::size_t(r)] = free++;
  // Names `node:component` of the free node DOFs, the mesh nodes split among the threads.
  map.names_.resize(std::size_t(free));
  const int nodes = int(mesh.position.size());
  run_tasks(threads, [&](int t) {
    for (int k = nodes * t / threads; k < nodes * (t + 1) / threads; ++k)
      for (int c = 0; c < nd; ++c)
        if (const int i = map.free_[std::size_t(k * nd + c)]; i >= 0) {
          const std::string_view component = component_name(comps[std::size_t(c)]);
          std::string& name = map.names_[std::size_t(i)];
          name.reserve(node_names[std::size_t(k)].size() + 1 + component.size());
          name.append(node_names[std::size_t(k)]).append(1, ':').append(component);
        }
  });
  for (std::size_t h = 0; h < hinge_names.size(); ++h)
    if (const int i = map.free_[std::size_t(node_raw) + h]; i >= 0)
      map.names_[std::size_t(i)] = std::move(hinge_names[h]);
  return mesh;
}

}  // namespace quell::fem
