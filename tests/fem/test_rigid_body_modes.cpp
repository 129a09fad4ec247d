// Kinematic rigid-body modes (sparse constraints, SuiteSparseQR null space): count and span on
// structures whose mechanisms are known by hand, and a lattice large enough to need the sparse
// path.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"

namespace quell::fem {
namespace {

// ‖K·R‖_F ≤ kNullResidual·‖K‖_F: a rigid motion is annihilated to rounding (ε ≈ 2e-16 times the
// few terms of a row of K; measured ≤ 1.3e-16).
constexpr double kNullResidual = 1e-14;
// An eigenvalue of K below this fraction of the largest is zero: a backward-stable symmetric
// eigensolver leaves ~ε·λmax (measured ≤ 8e-17), the softest flexible mode here is ~1e-6·λmax.
constexpr double kZeroEigenvalue = 1e-12;
// Kinematic relations between DOF values of a rigid mode (O(1) values, exact up to rounding;
// measured ≤ 3.3e-14 with lever arms up to 16 m).
constexpr double kKinematic = 1e-13;

const std::string kHeader2d = R"(materials: {steel: {E: 2.0e11, rho: 7850}}
sections: {bar: {shape: rectangle, width: 0.05, height: 0.05}}
)";

const std::string kHeader3d = R"(dimension: 3d
materials: {steel: {E: 2.0e11, rho: 7850, nu: 0.3}}
sections: {pipe: {shape: tube, diameter: 0.05, thickness: 0.004}}
)";

double relative_null_residual(const FeModel& fe) {
  return (fe.K * fe.rigid_modes).norm() / fe.K.norm();
}

// The smallest singular value of R. R's rows at the structure's nodes and hinges are an
// orthonormal null-space basis, rotations divided by the structure's size ℓ ≥ 1 m, so
// σ_min(R) ≥ 1/ℓ (1 m/ℓ in SI) for independent columns of the right scale.
double smallest_singular_value(const Eigen::MatrixXd& R) {
  return Eigen::BDCSVD<Eigen::MatrixXd>(R).singularValues().minCoeff();
}

// The nullity of K by a second method: the dense symmetric eigenvalues of K.
Eigen::Index dense_nullity(const FeModel& fe) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(fe.K),
                                                           Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  return (lambda.array().abs() <= kZeroEigenvalue * lambda.cwiseAbs().maxCoeff()).count();
}

// The mode values of DOF `address` (a row over the r modes).
Eigen::RowVectorXd at(const FeModel& fe, const std::string& address) {
  return fe.dofs.functional(address).transpose() * fe.rigid_modes;
}

// Count r = the mechanisms by hand; K·R = 0 (residual) and σ_min(R) ≥ 1/size (the columns are
// independent); r = nullity(K) from dense eigenvalues, which with K·R = 0 and rank R = r makes
// span R = null K.
void expect_rigid_basis(const FeModel& fe, Eigen::Index mechanisms, double size) {
  ASSERT_EQ(fe.rigid_modes.cols(), mechanisms);
  ASSERT_EQ(fe.rigid_modes.rows(), fe.dofs.size());
  EXPECT_LE(relative_null_residual(fe), kNullResidual);
  EXPECT_GE(smallest_singular_value(fe.rigid_modes), 1.0 / size);
  EXPECT_EQ(dense_nullity(fe), mechanisms);
}

// Oracle: a free body in a plane has 3 rigid motions (ux, uy, rz).
TEST(RigidBodyModes, FreeBeamInAPlaneHasThree) {
  const FeModel fe = assemble(parse_structure(kHeader2d + R"(mechanisms: 3
nodes: {a: [0, 0], b: [1, 0.5]}
links: {beam: {from: a, to: b, material: steel, section: bar, elements: 5}}
)"));
  expect_rigid_basis(fe, 3, std::hypot(1.0, 0.5));
}

// Oracle: a free body in space has 6 rigid motions; at every node u = u₀ + θ × p relates the
// translations to the (common) rotation θ.
TEST(RigidBodyModes, FreeBeamInSpaceHasSix) {
  const FeModel fe = assemble(parse_structure(kHeader3d + R"(mechanisms: 6
nodes: {a: [0, 0, 0], b: [1, 2, 3]}
links: {beam: {from: a, to: b, material: steel, section: pipe, elements: 4}}
)"));
  expect_rigid_basis(fe, 6, std::sqrt(14.0));
  // u_b − u_a = θ × (b − a) for θ = r_a = r_b, mode by mode.
  const Eigen::Vector3d d(1, 2, 3);
  for (Eigen::Index k = 0; k < 6; ++k) {
    Eigen::Vector3d ua, ub, ra, rb;
    for (int i = 0; i < 3; ++i) {
      const char* u[] = {"ux", "uy", "uz"};
      const char* r[] = {"rx", "ry", "rz"};
      ua[i] = at(fe, fmt::format("a:{}", u[i]))[k];
      ub[i] = at(fe, fmt::format("b:{}", u[i]))[k];
      ra[i] = at(fe, fmt::format("a:{}", r[i]))[k];
      rb[i] = at(fe, fmt::format("b:{}", r[i]))[k];
    }
    EXPECT_LE((ra - rb).norm(), kKinematic);
    EXPECT_LE((ub - ua - ra.cross(d)).norm(), kKinematic);
  }
}

const std::string kTwoLink = kHeader2d + R"(
nodes: {joint1: [0, 0], joint2: [1, 0], tip: [2, 0]}
links:
  link1: {from: joint1, to: joint2, material: steel, section: bar, elements: 4}
  link2: {from: joint2, to: tip, material: steel, section: bar, elements: 4}
supports: {joint1: pinned}
)";

// Oracle: the thesis's two-link arm, pinned at joint 1 with a free hinge at joint 2, has 2
// mechanisms (both links about joint 1; link 2 about the hinge); a straight arm along x moves
// only in y, and joint 1 stays put.
TEST(RigidBodyModes, TwoLinkArmHasTwo) {
  const FeModel fe = assemble(parse_structure("mechanisms: 2\n" + kTwoLink +
                                              "joints: {hinge: {type: revolute, node: joint2}}\n"));
  expect_rigid_basis(fe, 2, 2.0);
  EXPECT_LE(at(fe, "tip:ux").norm(), kKinematic);
  EXPECT_LE(at(fe, "joint2:ux").norm(), kKinematic);
  // joint2:uy = 1 m · joint1:rz (link 1 rotates rigidly about joint 1).
  EXPECT_LE((at(fe, "joint2:uy") - at(fe, "joint1:rz")).norm(), kKinematic);
}

// Oracle: a torsional spring at the hinge, or a spring to ground inside link 1 (an interior mesh
// node's DOF among the held functionals), each removes one of the arm's two mechanisms.
TEST(RigidBodyModes, SpringsRemoveMechanisms) {
  const FeModel stiff_hinge = assemble(
      parse_structure("mechanisms: 1\n" + kTwoLink +
                      "joints: {hinge: {type: revolute, node: joint2, stiffness: 1.0e5}}\n"));
  expect_rigid_basis(stiff_hinge, 1, 2.0);
  // Held hinge: the arm turns as one body, so the tip moves twice as far as joint 2.
  EXPECT_LE((at(stiff_hinge, "tip:uy") - 2.0 * at(stiff_hinge, "joint2:uy")).norm(), kKinematic);

  const FeModel grounded =
      assemble(parse_structure("mechanisms: 1\n" + kTwoLink +
                               "joints: {hinge: {type: revolute, node: joint2}}\n"
                               "springs: [{dof: link1@L/3:uy, stiffness: 1.0e6}]\n"));
  expect_rigid_basis(grounded, 1, 2.0);
  // Link 1 is held, so only link 2 turns about the hinge.
  EXPECT_LE(at(grounded, "joint2:uy").norm(), kKinematic);
  EXPECT_LE(at(grounded, "joint1:rz").norm(), kKinematic);
  // tip:uy = 1 m · θ for link 2's own rotation θ at the hinge, which is not zero.
  EXPECT_LE((at(grounded, "tip:uy") - at(grounded, "link2@0:rz")).norm(), kKinematic);
  EXPECT_GT(at(grounded, "link2@0:rz").norm(), 0.1);
}

// Oracle: a portal frame whose two column bases are guided horizontally (only ux free) sways
// rigidly: 1 mechanism, every node with the same ux and no uy or rotation.
TEST(RigidBodyModes, GuidedPortalFrameSways) {
  const FeModel fe = assemble(parse_structure(kHeader2d + R"(mechanisms: 1
nodes: {left: [0, 0], top_left: [0, 2], top_right: [3, 2], right: [3, 0]}
links:
  column1: {from: left, to: top_left, material: steel, section: bar, elements: 3}
  beam: {from: top_left, to: top_right, material: steel, section: bar, elements: 4}
  column2: {from: top_right, to: right, material: steel, section: bar, elements: 3}
supports: {left: {free: [ux]}, right: {free: [ux]}}
)"));
  expect_rigid_basis(fe, 1, std::hypot(3.0, 2.0));
  const double sway = at(fe, "left:ux")[0];
  EXPECT_GT(std::abs(sway), 0.1);
  for (const char* address : {"top_left:ux", "top_right:ux", "right:ux", "beam@L/2:ux"})
    EXPECT_NEAR(at(fe, address)[0], sway, kKinematic) << address;
  for (const char* address : {"top_left:uy", "top_right:rz", "beam@L/2:uy", "column1@L/3:rz"})
    EXPECT_NEAR(at(fe, address)[0], 0.0, kKinematic) << address;
}

// A 3D lattice of m × m nodes 1 m apart in the x–y plane (as bench/grillage.hpp's lattice),
// `elements` per link, pinned at the corner (0, 0, 0).
std::string lattice(int m, int elements) {
  std::string nodes, links;
  auto name = [](int i, int j) { return fmt::format("n{}_{}", i, j); };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      nodes += fmt::format("  {}: [{}, {}, 0]\n", name(i, j), i, j);
      const std::string tail =
          fmt::format("material: steel, section: pipe, elements: {}}}\n", elements);
      if (i + 1 < m)
        links +=
            fmt::format("  x{}_{}: {{from: {}, to: {}, {}", i, j, name(i, j), name(i + 1, j), tail);
      if (j + 1 < m)
        links +=
            fmt::format("  y{}_{}: {{from: {}, to: {}, {}", i, j, name(i, j), name(i, j + 1), tail);
    }
  return kHeader3d + "mechanisms: 3\nnodes:\n" + nodes + "links:\n" + links +
         "supports: {n0_0: pinned}\n";
}

// Oracle: a rigid frame pinned at one point keeps its 3 rotations about it; at every node
// r = θ and u = θ × p with the same θ (closed form), and K·R = 0 (residual), σ_min(R) ≥ 1/size. 12
// × 12 nodes, 4 elements per link: 1 584 constraints over 861 unknowns, 5 613 DOFs.
TEST(RigidBodyModes, PinnedLatticeKeepsItsThreeRotations) {
  const int m = 12;
  const FeModel fe = assemble(parse_structure(lattice(m, 4)));
  ASSERT_EQ(fe.rigid_modes.cols(), 3);
  EXPECT_LE(relative_null_residual(fe), kNullResidual);
  EXPECT_GE(smallest_singular_value(fe.rigid_modes), 1.0 / (m - 1) / std::sqrt(2.0));
  const char* u[] = {"ux", "uy", "uz"};
  const char* r[] = {"rx", "ry", "rz"};
  double worst = 0.0;
  for (int i = 0; i < m; i += 3)
    for (int j = 0; j < m; j += 2)
      for (Eigen::Index k = 0; k < 3; ++k) {
        Eigen::Vector3d displacement, rotation, theta;
        for (int c = 0; c < 3; ++c) {
          displacement[c] = at(fe, fmt::format("n{}_{}:{}", i, j, u[c]))[k];
          rotation[c] = at(fe, fmt::format("n{}_{}:{}", i, j, r[c]))[k];
          theta[c] = at(fe, fmt::format("n0_0:{}", r[c]))[k];
        }
        worst = std::max({worst, (rotation - theta).norm(),
                          (displacement - theta.cross(Eigen::Vector3d(i, j, 0))).norm()});
      }
  EXPECT_LE(worst, kKinematic * m);  // lever arms up to m·√2
}

}  // namespace
}  // namespace quell::fem
