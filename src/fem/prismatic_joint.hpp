// Prismatic (telescopic) joints (docs/structure-format.md `joints`, type prismatic): the overlap
// of the inner and the outer link at the structure's node positions, the bearing stations their
// meshes must have there, and the bearing springs that couple the two members. The geometry is
// taken from the nodes as placed (forward_kinematics.hpp), so the stations follow the extension.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"

namespace quell::fem {

// A prismatic joint as placed: the rear bearing at the inner's root, the front one at the outer's
// tip.
struct PrismaticGeometry {
  Eigen::Matrix3d frame;       // rows: the common axis, the outer's local y and z (link_frame)
  double overlap = 0.0;        // [m], from the inner's root to the outer's tip, > 0
  double outer_station = 0.0;  // fraction of the outer at the inner's root (rear bearing)
  double inner_station = 0.0;  // fraction of the inner at the outer's tip (front bearing)
};

// Throws InvalidArgument "joint 'NAME': ...{at}" (`at` says where, e.g. " at pose q4=0.5 m") when
// the links are not parallel and pointing the same way, the inner's root is off the outer's axis
// or behind the outer's root, the overlap vanishes (the inner's root at or beyond the outer's
// tip), or the inner's tip is inside the outer.
PrismaticGeometry prismatic_geometry(const Structure& s, const PrismaticJoint& joint,
                                     std::string_view at = {});

// link_mesh of link `link` with the bearing stations of the prismatic joints it belongs to.
std::vector<double> link_mesh_with_bearings(const Structure& s, int link);

// A bearing or drive spring: stiffness · f² with f the relative motion of the two members at a
// bearing along one direction (raw numbering).
struct BearingSpring {
  DofMap::RawFunctional f;
  double stiffness = 0.0;
};

// The springs of every prismatic joint with a positive stiffness: per bearing the transverse
// translations, the tilts and (in space) the twist; the drive along the axis at the rear one.
std::vector<BearingSpring> bearing_springs(const Structure& s, const DofMap& dofs);

}  // namespace quell::fem
