// Local stiffness and mass matrices of straight prismatic frame elements:
// - 2D (plane x–y): linear axial + Hermite cubic bending, thesis eqs. 3-6 and 3-12;
// - 3D: axial, Saint-Venant torsion and bending in the two principal planes.
// Euler–Bernoulli (no shear deformation, no rotary inertia — the thesis element) or Timoshenko
// (shear deformation and rotary inertia, Przemieniecki, "Theory of Matrix Structural Analysis",
// 1968, chs. 5 and 11). Consistent mass, or lumped by HRZ diagonal scaling (Hinton, Rock and
// Zienkiewicz 1976, Earthquake Eng. Struct. Dyn. 4, 245–249).
#pragma once

#include <Eigen/Core>

#include "quell/fem/section.hpp"

namespace quell::fem {

enum class BeamTheory { euler_bernoulli, timoshenko };
enum class MassModel { consistent, lumped };

// Material and section of one element. E, G, rho > 0 (SI: Pa, Pa, kg/m³).
struct BeamProperties {
  double E = 0.0;
  double G = 0.0;
  double rho = 0.0;
  SectionProperties section;
};

struct ElementMatrices {
  Eigen::MatrixXd K;  // local stiffness
  Eigen::MatrixXd M;  // local mass
};

// The same in fixed-size storage (N = 6 in a plane, 12 in space): no heap allocation, for
// assembly loops.
template <int N>
using FixedMatrix = Eigen::Matrix<double, N, N>;
template <int N>
struct FixedElementMatrices {
  FixedMatrix<N> K;  // local stiffness
  FixedMatrix<N> M;  // local mass
};

// 2D element of length L > 0, local DOFs (u1, v1, θ1, u2, v2, θ2): u axial, v transverse
// (deflection in the plane, along the local y = ez × x), θ = dv/dx. Bending uses section.Iy
// (the in-plane bending inertia, see SectionProperties) and, for Timoshenko, kappa_z.
ElementMatrices frame2d_element(const BeamProperties& beam, double L, BeamTheory theory,
                                MassModel mass);

// 3D element of length L > 0, local DOFs (u1, v1, w1, θx1, θy1, θz1, u2, …, θz2) in the
// right-handed local frame (x along the member; v along y, w along z); θz = dv/dx,
// θy = −dw/dx. Bending with v uses Iz (kappa_y), with w uses Iy (kappa_z); torsion GJ, with
// polar mass moment ρ(Iy + Iz).
ElementMatrices frame3d_element(const BeamProperties& beam, double L, BeamTheory theory,
                                MassModel mass);

// frame2d_element and frame3d_element in fixed-size storage (the same matrices). Throw
// InvalidArgument unless L > 0 and E, rho, A, Iy > 0 (in space also Iz, J, G > 0; Timoshenko
// also G, kappa_y, kappa_z > 0).
FixedElementMatrices<6> frame2d_element_fixed(const BeamProperties& beam, double L,
                                              BeamTheory theory, MassModel mass);
FixedElementMatrices<12> frame3d_element_fixed(const BeamProperties& beam, double L,
                                               BeamTheory theory, MassModel mass);

}  // namespace quell::fem
