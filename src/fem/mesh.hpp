// The mesh of a structure: mesh nodes (the structure's nodes first, then each link's interior
// nodes), raw DOF numbering (node DOFs, then one own-rotation DOF per released link end at a
// revolute joint — the double node), supports, and the resulting DofMap.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "quell/fem/fe_model.hpp"

namespace quell::fem {

struct Mesh {
  std::vector<Eigen::Vector3d> position;  // per mesh node [m]
  std::vector<int> owner;                 // per mesh node: its link if interior, −1 otherwise
  int raw_size = 0;
  DofMap dofs;
};

// Position of a component in a node's DOF list (ux uy rz in a plane; ux … rz in space), −1 if
// the dimension has no such component.
int component_slot(Dimension d, Component c);

// Local axes of a link at its nodes' positions: rows x (along the member), y, z (z from `up`; in
// a plane z = global z).
Eigen::Matrix3d link_frame(const Structure& s, const Link& link);

class MeshBuilder {
 public:
  // The mesh and DOF map of s; `threads` (≥ 1) threads format the DOF names.
  static Mesh build(const Structure& s, int threads);
};

}  // namespace quell::fem
