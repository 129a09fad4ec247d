// FeModel: the assembled finite-element model of a Structure — sparse stiffness K, mass M and
// joint damping C over the free DOFs, the DOF map that names them, the element list, and the
// rigid-body motions the structure's mechanisms allow (found kinematically, not numerically).
//
//   FeModel fe = assemble(read_structure("examples/two_link/structure.yaml"));
//   fe.K, fe.M                          // n × n, symmetric, full storage
//   fe.dofs.functional("tip:uy")        // the DOF as a row over the n free DOFs
//   fe.rigid_modes                      // n × r, K·rigid_modes = 0
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "quell/fem/frame_element.hpp"
#include "quell/fem/structure.hpp"

namespace quell::fem {

// The free DOFs of an assembled structure: their names, and the resolution of DOF addresses
// (`tip:uy`) to them. Internally DOFs are numbered "raw" first (every mesh node's DOFs, then the
// hinges' own rotations) and supports remove the fixed ones.
class DofMap {
 public:
  DofMap() = default;

  // Number of free DOFs (the size of K and M).
  Eigen::Index size() const { return Eigen::Index(names_.size()); }
  // Canonical address of each free DOF: `node:ux` for a structure node, `link@0.25L:uy` for a
  // mesh node inside a link, `link@0:rz` / `link@L:rz` for a link's own rotation at a hinge.
  const std::vector<std::string>& names() const { return names_; }

  // The value of DOF `address` (`tip:uy`, `link1@L/6:rz`, `joint2:rz`, …) as a linear functional
  // of the free DOFs: value = functional · q. It is a unit vector for a plain DOF, zero for a
  // fixed one, and a combination for the rotation of a link end at a hinge with an oblique axis.
  // At a hinge, `NODE:rz` (or the joint's name) is the rotation of the links the joint does not
  // release; `LINK@0:rz` / `LINK@L:rz` is a released link's own rotation.
  // Throws InvalidArgument for an unknown point or component (naming the nearest valid one) or a
  // station that is not a mesh node (declare it under `points:` so the mesh has a node there).
  Eigen::SparseVector<double> functional(std::string_view address) const;
  Eigen::SparseVector<double> functional(const DofAddress& address) const;

  // The mesh nodes of link `link`, from its first node to its last.
  const std::vector<int>& link_nodes(int link) const { return link_nodes_[std::size_t(link)]; }

  // Raw DOF → free DOF (−1 if fixed).
  int free_index(int raw) const { return free_[std::size_t(raw)]; }

  // A DOF in raw numbering (before supports remove the fixed ones) as Σ coefficient·raw[index].
  using RawFunctional = std::vector<std::pair<int, double>>;
  // The raw functional of component c at point p (a link end at a hinge: the link's rotation).
  RawFunctional raw_functional(const PointRef& p, Component c) const;
  // The same at mesh node `node`, seen from the end `end` (0 from, 1 to) of `link`; link = −1
  // for the node itself.
  RawFunctional raw_functional(int node, int link, int end, Component c) const;
  // A raw functional has at most this many terms (a rotation at an oblique hinge: the node's
  // three rotations and the link's own).
  static constexpr int kMaxTerms = 4;
  using RawTerms = std::array<std::pair<int, double>, kMaxTerms>;
  // raw_functional(node, link, end, c) written to `terms` without allocating; returns the number
  // of terms.
  int raw_terms(int node, int link, int end, Component c, RawTerms& terms) const;
  Dimension dimension() const { return structure_.dimension; }
  // The structure the map was built from (its names, for messages and listings).
  const Structure& structure() const { return structure_; }

 private:
  friend class MeshBuilder;
  // `address` names the point in messages.
  RawFunctional raw_functional(const PointRef& p, Component c, std::string_view address) const;
  int mesh_node(const PointRef& p, std::string_view address) const;
  Eigen::SparseVector<double> to_free(const RawFunctional& f) const;

  Structure structure_;                              // for point names
  int node_dofs_ = 0;                                // DOFs per mesh node (3 or 6)
  std::vector<std::vector<int>> link_nodes_;         // per link: its mesh nodes, start … end
  std::vector<std::vector<double>> link_fractions_;  // per link: their fractions along it
  std::vector<std::array<int, 2>> hinge_dof_;  // per link and end: raw own-rotation DOF or −1
  std::vector<Eigen::Vector3d> hinge_axis_;    // per link: its hinge axis (if released)
  std::vector<int> free_;                      // raw → free (−1 fixed)
  std::vector<std::string> names_;             // free → address
};

// One element as assembled: its global element DOF vector (6 in a plane, 12 in space, global
// axes, order ux uy [uz] [rx ry] rz per end) is gather · q(dofs).
struct FeElement {
  int link = -1;
  double length = 0.0;
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // rows: local x, y, z in global axes
  BeamProperties beam;
  BeamTheory theory = BeamTheory::euler_bernoulli;
  MassModel mass = MassModel::consistent;
  std::vector<int> dofs;   // free DOF indices
  Eigen::MatrixXd gather;  // (6 or 12) × dofs.size()
};

struct FeModel {
  Dimension dimension = Dimension::plane;
  Eigen::SparseMatrix<double> K;  // stiffness, n × n
  Eigen::SparseMatrix<double> M;  // mass, n × n, positive definite
  Eigen::SparseMatrix<double> C;  // damping of the joints' dampers (zero when none), n × n
  DofMap dofs;
  std::vector<FeElement> elements;
  Eigen::MatrixXd rigid_modes;  // n × r basis of the rigid-body motions (K·R = 0), r = mechanisms
  std::vector<double> element_damping;  // per element: its material's damping ratio ζ
};

struct AssemblyOptions {
  // Threads of the element loops and the sparse assembly; 0: std::thread::hardware_concurrency(),
  // at most one per 2000 elements. K, M and C are the same bit for bit for every count.
  int threads = 0;
};

// Assembles K, M, C of a structure: frame elements per link (thesis eqs. 3-6, 3-12 in a plane),
// a double node at each revolute joint, supports, lumped masses, springs, the bearing and drive
// springs of prismatic joints (at stations placed from the nodes' positions). K and M share one
// sparsity pattern (the union of the elements', masses' and springs' entries, explicit zeros
// included) and are exactly symmetric. Linear time and memory in the number of elements.
// Throws FileError (file:line:column: field: message) when the structure is disconnected, or
// when its number of rigid-body modes differs from the declared `mechanisms`; InvalidArgument
// for options.threads < 0.
FeModel assemble(const Structure& structure, const AssemblyOptions& options = {});

// Rotation T from the element's global DOF vector to its local one (blocks of the frame).
Eigen::MatrixXd element_rotation(const FeElement& element, Dimension dimension);
// Local element matrices (frame2d_element / frame3d_element of the element's properties).
ElementMatrices local_element_matrices(const FeElement& element, Dimension dimension);
// Element matrices in global axes for the element's gathered DOF vector: (Tᵀ K T, Tᵀ M T).
ElementMatrices global_element_matrices(const FeElement& element, Dimension dimension);

}  // namespace quell::fem
