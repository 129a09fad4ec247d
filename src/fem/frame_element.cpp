// Frame element matrices. Euler–Bernoulli blocks: thesis eqs. 3-6 (stiffness) and 3-12
// (consistent mass, with the 13·l entry the OCR drops); Timoshenko bending block: Przemieniecki,
// "Theory of Matrix Structural Analysis" (1968), ch. 5 (stiffness, Φ = 12EI/(κGAl²)) and ch. 11
// (consistent mass with shear and rotary inertia, r² = I/A); HRZ lumping: Hinton, Rock and
// Zienkiewicz (1976).
#include "quell/fem/frame_element.hpp"

#include <array>
#include <span>

#include "quell/base/error.hpp"

namespace quell::fem {
namespace {

using Matrix2 = Eigen::Matrix2d;
using Matrix4 = Eigen::Matrix4d;

struct Block2 {
  Matrix2 K, M;
};
struct Block4 {
  Matrix4 K, M;
};

// Axial or torsion bar: stiffness k·[1 −1; −1 1]/l, consistent mass m·l·[2 1; 1 2]/6.
Block2 bar_block(double stiffness, double mass_per_length, double l) {
  Block2 b;
  b.K << 1.0, -1.0, -1.0, 1.0;
  b.K *= stiffness / l;
  b.M << 2.0, 1.0, 1.0, 2.0;
  b.M *= mass_per_length * l / 6.0;
  return b;
}

// Bending in one plane, DOFs (v1, θ1, v2, θ2) with θ = dv/dx. phi = 0 and r2 = 0 give the
// Euler–Bernoulli element of the thesis.
Block4 bending_block(double EI, double rhoA, double l, double phi, double r2) {
  Block4 b;
  const double l2 = l * l;
  b.K << 12.0, 6.0 * l, -12.0, 6.0 * l,                       //
      6.0 * l, (4.0 + phi) * l2, -6.0 * l, (2.0 - phi) * l2,  //
      -12.0, -6.0 * l, 12.0, -6.0 * l,                        //
      6.0 * l, (2.0 - phi) * l2, -6.0 * l, (4.0 + phi) * l2;
  b.K *= EI / (l2 * l * (1.0 + phi));

  const double p = phi, p2 = phi * phi, q = r2 / l2;
  const double m11 = 13.0 / 35.0 + 7.0 * p / 10.0 + p2 / 3.0 + 6.0 * q / 5.0;
  const double m12 = (11.0 / 210.0 + 11.0 * p / 120.0 + p2 / 24.0 + (0.1 - p / 2.0) * q) * l;
  const double m13 = 9.0 / 70.0 + 3.0 * p / 10.0 + p2 / 6.0 - 6.0 * q / 5.0;
  const double m14 = -(13.0 / 420.0 + 3.0 * p / 40.0 + p2 / 24.0 - (0.1 - p / 2.0) * q) * l;
  const double m22 =
      (1.0 / 105.0 + p / 60.0 + p2 / 120.0 + (2.0 / 15.0 + p / 6.0 + p2 / 3.0) * q) * l2;
  const double m24 =
      -(1.0 / 140.0 + p / 60.0 + p2 / 120.0 + (1.0 / 30.0 + p / 6.0 - p2 / 6.0) * q) * l2;
  b.M << m11, m12, m13, m14,  //
      m12, m22, -m14, m24,    //
      m13, -m14, m11, -m12,   //
      m14, m24, -m12, m22;
  b.M *= rhoA * l / ((1.0 + phi) * (1.0 + phi));
  return b;
}

// Bending block of one plane with the theory's Φ and r².
Block4 bending(const BeamProperties& beam, double I, double kappa, double l, BeamTheory theory) {
  const double A = beam.section.A;
  if (theory == BeamTheory::euler_bernoulli)
    return bending_block(beam.E * I, beam.rho * A, l, 0, 0);
  const double phi = 12.0 * beam.E * I / (kappa * beam.G * A * l * l);
  return bending_block(beam.E * I, beam.rho * A, l, phi, I / A);
}

template <class Block, int N>
void scatter(const Block& b, std::span<const int> dofs, FixedElementMatrices<N>& e) {
  for (std::size_t i = 0; i < dofs.size(); ++i)
    for (std::size_t j = 0; j < dofs.size(); ++j) {
      e.K(dofs[i], dofs[j]) += b.K(Eigen::Index(i), Eigen::Index(j));
      e.M(dofs[i], dofs[j]) += b.M(Eigen::Index(i), Eigen::Index(j));
    }
}

// θy = −dw/dx: the x–z plane block is the x–y block with the rotations' signs flipped.
Block4 flip_rotations(Block4 b) {
  const Eigen::Vector4d s(1.0, -1.0, 1.0, -1.0);
  b.K = s.asDiagonal() * b.K * s.asDiagonal();
  b.M = s.asDiagonal() * b.M * s.asDiagonal();
  return b;
}

// HRZ lumping of one family of DOFs (axial, torsion, or one bending plane): keep the diagonal,
// scaled so that the translational (or, for torsion, rotational) entries `primary` sum to the
// family's total inertia.
template <int N>
void lump_family(const Eigen::Matrix<double, N, N>& consistent, std::span<const int> family,
                 std::span<const int> primary, double total, Eigen::Matrix<double, N, N>& lumped) {
  double sum = 0.0;
  for (int i : primary) sum += consistent(i, i);
  for (int i : family) lumped(i, i) = consistent(i, i) * total / sum;
}

void check_arguments(const BeamProperties& beam, double L, BeamTheory theory) {
  const SectionProperties& s = beam.section;
  require(L > 0.0, "frame element: length must be > 0, got {}", L);
  require(beam.E > 0.0 && beam.rho > 0.0 && s.A > 0.0 && s.Iy > 0.0,
          "frame element: need E, rho, A, Iy > 0, got {}, {}, {}, {}", beam.E, beam.rho, s.A, s.Iy);
  require(
      theory == BeamTheory::euler_bernoulli || (beam.G > 0.0 && s.kappa_y > 0.0 && s.kappa_z > 0.0),
      "frame element: the Timoshenko option needs G, kappa_y, kappa_z > 0, got {}, {}, {}", beam.G,
      s.kappa_y, s.kappa_z);
}

}  // namespace

FixedElementMatrices<6> frame2d_element_fixed(const BeamProperties& beam, double L,
                                              BeamTheory theory, MassModel mass) {
  check_arguments(beam, L, theory);
  FixedElementMatrices<6> e{FixedMatrix<6>::Zero(), FixedMatrix<6>::Zero()};
  constexpr std::array axial{0, 3};
  constexpr std::array plane{1, 2, 4, 5};
  const double A = beam.section.A;
  scatter(bar_block(beam.E * A, beam.rho * A, L), axial, e);
  scatter(bending(beam, beam.section.Iy, beam.section.kappa_z, L, theory), plane, e);
  if (mass == MassModel::consistent) return e;
  FixedMatrix<6> lumped = FixedMatrix<6>::Zero();
  const double m = beam.rho * A * L;
  lump_family(e.M, axial, axial, m, lumped);
  lump_family(e.M, plane, std::array{1, 4}, m, lumped);
  e.M = lumped;
  return e;
}

FixedElementMatrices<12> frame3d_element_fixed(const BeamProperties& beam, double L,
                                               BeamTheory theory, MassModel mass) {
  check_arguments(beam, L, theory);
  const SectionProperties& s = beam.section;
  require(s.Iz > 0.0 && s.J > 0.0 && beam.G > 0.0,
          "3D frame element: need Iz, J, G > 0, got {}, {}, {}", s.Iz, s.J, beam.G);
  FixedElementMatrices<12> e{FixedMatrix<12>::Zero(), FixedMatrix<12>::Zero()};
  constexpr std::array axial{0, 6};
  constexpr std::array torsion{3, 9};
  constexpr std::array plane_xy{1, 5, 7, 11};  // v, θz
  constexpr std::array plane_xz{2, 4, 8, 10};  // w, θy
  const double Ip = s.Iy + s.Iz;
  scatter(bar_block(beam.E * s.A, beam.rho * s.A, L), axial, e);
  scatter(bar_block(beam.G * s.J, beam.rho * Ip, L), torsion, e);
  scatter(bending(beam, s.Iz, s.kappa_y, L, theory), plane_xy, e);
  scatter(flip_rotations(bending(beam, s.Iy, s.kappa_z, L, theory)), plane_xz, e);
  if (mass == MassModel::consistent) return e;
  FixedMatrix<12> lumped = FixedMatrix<12>::Zero();
  const double m = beam.rho * s.A * L;
  lump_family(e.M, axial, axial, m, lumped);
  lump_family(e.M, torsion, torsion, beam.rho * Ip * L, lumped);
  lump_family(e.M, plane_xy, std::array{1, 7}, m, lumped);
  lump_family(e.M, plane_xz, std::array{2, 8}, m, lumped);
  e.M = lumped;
  return e;
}

ElementMatrices frame2d_element(const BeamProperties& beam, double L, BeamTheory theory,
                                MassModel mass) {
  const FixedElementMatrices<6> e = frame2d_element_fixed(beam, L, theory, mass);
  return {e.K, e.M};
}

ElementMatrices frame3d_element(const BeamProperties& beam, double L, BeamTheory theory,
                                MassModel mass) {
  const FixedElementMatrices<12> e = frame3d_element_fixed(beam, L, theory, mass);
  return {e.K, e.M};
}

}  // namespace quell::fem
