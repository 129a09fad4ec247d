// Prismatic (telescopic) joints: two coaxial links overlapping over a length that follows the
// extension, coupled at a front bearing (the outer's tip) and a rear one (the inner's root) by
// springs on the members' relative motion at coincident points, each a constraint by penalty
// (Cook, Malkus, Plesha and Witt, "Concepts and Applications of Finite Element Analysis", 4th
// ed., §9.2–9.3: a stiff spring between the constrained DOFs), the axial motion free or held by
// the drive stiffness. Coincident points keep the springs unstretched in every rigid motion, so
// the kinematic rigid-body modes stay exact.
#include "fem/prismatic_joint.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fem/mesh.hpp"
#include "quell/base/error.hpp"

namespace quell::fem {
namespace {

// Directions closer than this (1 − cos of the angle) are parallel; points closer than this
// fraction of the outer's length coincide (the reader's zero-length threshold is 1e-12 of the
// structure's size; a drawn telescope is placed by one rigid transformation, exact to ~1e-15).
constexpr double kParallel = 1e-9;
constexpr double kCoincident = 1e-9;

// The point at `fraction` of link `l`: its end (with the link, for a hinge's own rotation) or an
// interior station.
PointRef station(const Structure& s, int l, double fraction) {
  const Link& link = s.links[std::size_t(l)];
  if (fraction <= kStationTolerance) return {link.from, l, 0.0};
  if (fraction >= 1.0 - kStationTolerance) return {link.to, l, 1.0};
  return {-1, l, fraction};
}

// The relative motion (b − a) of two coincident points along direction n: translations
// (rotation = false) or rotations.
DofMap::RawFunctional relative_motion(const Structure& s, const DofMap& dofs, const PointRef& a,
                                      const PointRef& b, const Eigen::Vector3d& n, bool rotation) {
  DofMap::RawFunctional f;
  for (Component c : node_components(s.dimension)) {
    const double w = n[int(c) % 3];
    if ((int(c) >= 3) != rotation || w == 0.0) continue;
    for (const auto& [raw, v] : dofs.raw_functional(b, c)) f.emplace_back(raw, w * v);
    for (const auto& [raw, v] : dofs.raw_functional(a, c)) f.emplace_back(raw, -w * v);
  }
  return f;
}

}  // namespace

PrismaticGeometry prismatic_geometry(const Structure& s, const PrismaticJoint& joint,
                                     std::string_view at) {
  const Link& outer = s.links[std::size_t(joint.outer)];
  const Link& inner = s.links[std::size_t(joint.inner)];
  const Eigen::Vector3d root = s.nodes[std::size_t(outer.from)].position;
  const Eigen::Vector3d tip = s.nodes[std::size_t(outer.to)].position;
  const Eigen::Vector3d inner_root = s.nodes[std::size_t(inner.from)].position;
  const Eigen::Vector3d inner_tip = s.nodes[std::size_t(inner.to)].position;
  const double length = (tip - root).norm(), inner_length = (inner_tip - inner_root).norm();
  PrismaticGeometry g;
  g.frame = link_frame(s, outer);
  const Eigen::Vector3d x = g.frame.row(0).transpose();
  const double cosine = x.dot((inner_tip - inner_root) / inner_length);
  require(cosine >= 1.0 - kParallel,
          "joint '{}': the inner link '{}' is not parallel to the outer '{}' and pointing the same "
          "way (at {:.6g} deg){}",
          joint.name, inner.name, outer.name,
          std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi, at);
  const double along = (inner_root - root).dot(x);
  const double off = (inner_root - root - along * x).norm();
  require(off <= kCoincident * length,
          "joint '{}': the inner link's root is {:.6g} m off the outer link's axis{}", joint.name,
          off, at);
  require(along >= -kCoincident * length,
          "joint '{}': the inner link's root is {:.6g} m behind the outer link's root{}",
          joint.name, -along, at);
  g.overlap = length - std::max(along, 0.0);
  require(g.overlap > kCoincident * length,
          "joint '{}': the overlap of '{}' and '{}' vanishes (the inner's root is {:.6g} m beyond "
          "the outer's tip){}",
          joint.name, inner.name, outer.name, -g.overlap, at);
  require(g.overlap <= inner_length * (1.0 + kCoincident),
          "joint '{}': the inner link's tip is inside the outer link (overlap {:.6g} m, inner "
          "link {:.6g} m){}",
          joint.name, g.overlap, inner_length, at);
  g.outer_station = std::max(along, 0.0) / length;
  g.inner_station = std::min(g.overlap / inner_length, 1.0);
  return g;
}

std::vector<double> link_mesh_with_bearings(const Structure& s, int link) {
  Link l = s.links[std::size_t(link)];
  for (const PrismaticJoint& joint : s.prismatic_joints) {
    if (joint.outer != link && joint.inner != link) continue;
    const PrismaticGeometry g = prismatic_geometry(s, joint);
    const double f = joint.outer == link ? g.outer_station : g.inner_station;
    l.stations.insert(std::upper_bound(l.stations.begin(), l.stations.end(), f), f);
  }
  return link_mesh(l);
}

std::vector<BearingSpring> bearing_springs(const Structure& s, const DofMap& dofs) {
  std::vector<BearingSpring> springs;
  auto add = [&](const PointRef& a, const PointRef& b, const Eigen::Vector3d& n, bool rotation,
                 double k) {
    if (k > 0.0) springs.push_back({relative_motion(s, dofs, a, b, n, rotation), k});
  };
  const bool space = s.dimension == Dimension::space;
  for (const PrismaticJoint& joint : s.prismatic_joints) {
    const PrismaticGeometry g = prismatic_geometry(s, joint);
    const Eigen::Vector3d x = g.frame.row(0), y = g.frame.row(1), z = g.frame.row(2);
    const PointRef rear_outer = station(s, joint.outer, g.outer_station);
    const PointRef rear_inner = station(s, joint.inner, 0.0);
    const PointRef front_outer = station(s, joint.outer, 1.0);
    const PointRef front_inner = station(s, joint.inner, g.inner_station);
    for (const auto& [a, b] : {std::pair{rear_outer, rear_inner}, {front_outer, front_inner}}) {
      add(a, b, y, false, joint.translation);
      if (space) {
        add(a, b, z, false, joint.translation);
        add(a, b, y, true, joint.rotation);
        add(a, b, x, true, joint.torsion);
      }
      add(a, b, z, true, joint.rotation);  // in a plane: the in-plane tilt rz
    }
    add(rear_outer, rear_inner, x, false, joint.drive);
  }
  return springs;
}

}  // namespace quell::fem
