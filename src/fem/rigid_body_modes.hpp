// Rigid-body motions of a meshed structure found kinematically: every link moves as a rigid body
// (u = u₀ + θ × (p − p₀), rotation θ), consistent at the joints and supports, with springs and
// stiff hinges held unstretched. Their span is the null space of K for frame elements with
// positive EA, EI (and GJ in space), so the count is the structure's number of mechanisms.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "fem/mesh.hpp"

namespace quell::fem {

// n_free × r basis of the rigid-body motions (columns not normalized: at the structure's nodes
// and hinges they are an orthonormal basis of the kinematic null space, rotations there divided
// by the structure's size, so σ_min ≥ min(1, 1/size)). `held` lists raw functionals that must
// vanish in a rigid motion (springs, hinges with stiffness). Sparse throughout: O(nnz) for the
// constraints and the expansion to the free DOFs (times r), a sparse QR for the null space.
// Throws NumericalError if the sparse QR fails or its rank decision leaves a residual.
Eigen::MatrixXd rigid_body_modes(const Structure& s, const Mesh& mesh,
                                 const std::vector<DofMap::RawFunctional>& held);

}  // namespace quell::fem
