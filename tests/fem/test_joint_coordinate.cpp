// The joint-coordinate model of planar chains (thesis section 3.2, Appendix G) against the nodal
// assembly, closed-form rigid-body mass matrices, and invariants.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/joint_coordinate_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_model.hpp"
#include "quell_test/structures.hpp"

namespace quell {
namespace {

using fem::JointCoordinateModel;
using testing::bent_two_link_yaml;
using testing::kArea;
using testing::kLength;
using testing::kRho;
constexpr double kPi = std::numbers::pi;
constexpr double kLinkMass = kRho * kArea * kLength;

// Selection P of the nodal DOFs whose names do not end in `:ux` (nodal q = P·q_sub).
Eigen::SparseMatrix<double> transverse_selection(const fem::FeModel& fe) {
  std::vector<Eigen::Triplet<double>> t;
  int column = 0;
  for (std::size_t i = 0; i < fe.dofs.names().size(); ++i)
    if (!fe.dofs.names()[i].ends_with(":ux")) t.emplace_back(int(i), column++, 1.0);
  Eigen::SparseMatrix<double> P(fe.dofs.size(), column);
  P.setFromTriplets(t.begin(), t.end());
  return P;
}

ModalSolution solve(const JointCoordinateModel& jc) {
  return modal_analysis(jc.K, jc.M, jc.rigid_modes, {.method = EigenMethod::dense});
}

// Oracle: a second method — the nodal assembly (double node at the hinge) with its axial DOFs
// removed. In the straight configuration the nodal model's axial motion (along x) decouples
// exactly from the transverse one, and the joint-coordinate model is axially rigid, so the fair
// comparison is the nodal model constrained to u_x = 0: both span the same Hermite space of
// transverse motions, with the same energies, and must agree to rounding.
TEST(JointCoordinate, StraightAgreesWithAxiallyRigidNodalModel) {
  constexpr double kFrequencyTolerance = 1e-8;  // issue 3; the dense solver loses ~ε·cond(M)
  constexpr double kRowTolerance = 1e-7;        // eigenvector rounding ~ε·‖K‖/gap
  const fem::Structure s = fem::parse_structure(testing::two_link_yaml(20));
  const fem::FeModel fe = fem::assemble(s);
  const Eigen::SparseMatrix<double> P = transverse_selection(fe);
  const Eigen::SparseMatrix<double> K = P.transpose() * fe.K * P, M = P.transpose() * fe.M * P;
  const Eigen::MatrixXd R = P.transpose() * fe.rigid_modes;
  const ModalSolution nodal = modal_analysis(K, M, R, {.method = EigenMethod::dense});
  const JointCoordinateModel jc = fem::joint_coordinate_model(s);
  const ModalSolution joint = solve(jc);
  ASSERT_EQ(joint.omega.size(), nodal.omega.size());
  ASSERT_EQ(joint.rigid_modes, 2);
  const Eigen::RowVectorXd tip_nodal =
      Eigen::RowVectorXd(
          Eigen::VectorXd(P.transpose() * fe.dofs.functional("tip:uy")).transpose()) *
      nodal.Z;
  const Eigen::RowVectorXd tip_joint =
      Eigen::RowVectorXd(Eigen::VectorXd(jc.functional("tip:uy")).transpose()) * joint.Z;
  double worst_frequency = 0.0, worst_row = 0.0;
  for (Eigen::Index k = 2; k < joint.omega.size(); ++k)
    worst_frequency = std::max(worst_frequency, std::abs(joint.omega[k] / nodal.omega[k] - 1.0));
  // Rows of the lower half of the spectrum: the mesh's top modes come in near-degenerate pairs
  // whose vectors only the pair's subspace defines.
  for (Eigen::Index k = 2; k < joint.omega.size() / 2; ++k) {
    const double row = std::abs(std::abs(tip_joint[k]) - std::abs(tip_nodal[k]));
    worst_row = std::max(worst_row, row / tip_nodal.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst_frequency, kFrequencyTolerance);
  EXPECT_LE(worst_row, kRowTolerance);
  std::cout << fmt::format(
      "straight: max rel. frequency diff {:.2e} over {} flexible modes, "
      "tip rows {:.2e}\n",
      worst_frequency, joint.omega.size() - 2, worst_row);
}

// Oracle: a second method — the nodal assembly of the same bent structure, which also carries
// axial flexibility (stiffer by EA·L²/EI = 1.2·10⁵ than bending, so it lowers the flexible
// frequencies a little): within 0.5% on the first six flexible modes (issue 3).
TEST(JointCoordinate, BentAgreesWithNodalModel) {
  constexpr double kTolerance = 5e-3;
  constexpr double kRounding = 1e-9;  // dense eigensolver, ε·λmax/λ on the lowest modes
  for (const double degrees : {30.0, 60.0, 90.0}) {
    const fem::Structure s = fem::parse_structure(bent_two_link_yaml(20, degrees * kPi / 180.0));
    const ModalSolution nodal = modal_analysis(fem::assemble(s), {.method = EigenMethod::dense});
    const JointCoordinateModel jc = fem::joint_coordinate_model(s);
    EXPECT_NEAR(jc.angles[1], degrees * kPi / 180.0, 1e-14);
    const ModalSolution joint = solve(jc);
    ASSERT_EQ(nodal.rigid_modes, 2);
    ASSERT_EQ(joint.rigid_modes, 2);
    double worst = 0.0;
    std::string per_mode;
    for (Eigen::Index k = 2; k < 8; ++k) {
      worst = std::max(worst, std::abs(joint.omega[k] / nodal.omega[k] - 1.0));
      // Rayleigh–Ritz: the axially rigid model is the nodal one constrained, so no lower.
      EXPECT_GE(joint.omega[k], nodal.omega[k] * (1.0 - kRounding)) << "mode " << k + 1;
      per_mode += fmt::format(" {:.2e}", joint.omega[k] / nodal.omega[k] - 1.0);
    }
    EXPECT_LE(worst, kTolerance) << "θ2 = " << degrees << "°";
    std::cout << fmt::format("θ2 = {}°: joint/nodal − 1 on six flexible modes:{}\n", degrees,
                             per_mode);
  }
}

// The nodal stiffness with every element's axial stiffness EA/l multiplied by 1 + `extra`.
Eigen::SparseMatrix<double> stiffen_axially(const fem::FeModel& fe, double extra) {
  Eigen::MatrixXd K(fe.K);
  for (const fem::FeElement& e : fe.elements) {
    const Eigen::MatrixXd TG = fem::element_rotation(e, fe.dimension) * e.gather;
    const Eigen::VectorXd stretch = (TG.row(3) - TG.row(0)).transpose();  // u2 − u1
    const Eigen::MatrixXd k =
        extra * e.beam.E * e.beam.section.A / e.length * stretch * stretch.transpose();
    for (std::size_t i = 0; i < e.dofs.size(); ++i)
      for (std::size_t j = 0; j < e.dofs.size(); ++j)
        K(e.dofs[i], e.dofs[j]) += k(Eigen::Index(i), Eigen::Index(j));
  }
  return K.sparseView();
}

// Oracle: a second method — the bent nodal model with its axial stiffness raised 10⁴-fold
// approaches the axially rigid joint-coordinate model: the 0.1–0.3% gap above is all axial
// flexibility, not kinematics.
TEST(JointCoordinate, BentAgreesWithAxiallyStiffenedNodalModel) {
  constexpr double kExtra = 1e4;
  constexpr double kTolerance = 1e-5;  // axial compliance left: ~(gap above)/10⁴; rounding of
                                       // the stiffened K: ε·λmax/λ ≈ 1e-7
  for (const double degrees : {30.0, 60.0, 90.0}) {
    const fem::Structure s = fem::parse_structure(bent_two_link_yaml(20, degrees * kPi / 180.0));
    const fem::FeModel fe = fem::assemble(s);
    const ModalSolution nodal = modal_analysis(stiffen_axially(fe, kExtra), fe.M, fe.rigid_modes,
                                               {.method = EigenMethod::dense});
    const JointCoordinateModel jc = fem::joint_coordinate_model(s);
    const ModalSolution joint = solve(jc);
    const Eigen::RowVectorXd tip_nodal =
        Eigen::RowVectorXd(Eigen::VectorXd(fe.dofs.functional("tip:uy")).transpose()) * nodal.Z;
    const Eigen::RowVectorXd tip_joint =
        Eigen::RowVectorXd(Eigen::VectorXd(jc.functional("tip:uy")).transpose()) * joint.Z;
    double worst = 0.0, worst_row = 0.0;
    for (Eigen::Index k = 2; k < 8; ++k) {
      worst = std::max(worst, std::abs(joint.omega[k] / nodal.omega[k] - 1.0));
      worst_row = std::max(worst_row, std::abs(std::abs(tip_joint[k]) - std::abs(tip_nodal[k])) /
                                          tip_nodal.segment(2, 6).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, kTolerance) << "θ2 = " << degrees << "°";
    EXPECT_LE(worst_row, kTolerance) << "θ2 = " << degrees << "°";
    std::cout << fmt::format(
        "θ2 = {}°, axial stiffness ×{:g}: max rel. diff {:.2e}, tip rows {:.2e}\n", degrees,
        1 + kExtra, worst, worst_row);
  }
}

// Oracle: the same configuration reached two ways — linearizing the straight drawing about
// θ2 = 60° gives the model of the structure drawn bent at 60°.
TEST(JointCoordinate, ExplicitConfigurationEqualsDrawnOne) {
  constexpr double kTolerance = 1e-12;  // the same sums, positions differing by rounding
  const double theta2 = kPi / 3.0;
  const JointCoordinateModel drawn =
      fem::joint_coordinate_model(fem::parse_structure(bent_two_link_yaml(4, theta2)));
  const JointCoordinateModel turned = fem::joint_coordinate_model(
      fem::parse_structure(testing::two_link_yaml(4)), Eigen::Vector2d(0.0, theta2));
  EXPECT_LE((Eigen::MatrixXd(drawn.M) - Eigen::MatrixXd(turned.M)).norm(),
            kTolerance * drawn.M.norm());
  EXPECT_LE((Eigen::MatrixXd(drawn.K) - Eigen::MatrixXd(turned.K)).norm(),
            kTolerance * drawn.K.norm());
}

// Oracle: the mechanism — a pin and a free hinge give two rigid modes (θ1, θ2) that K
// annihilates exactly, reported at ω = 0, in any configuration.
TEST(JointCoordinate, TwoRigidModesAtZero) {
  const JointCoordinateModel jc = fem::joint_coordinate_model(
      fem::parse_structure(testing::two_link_yaml(6)), Eigen::Vector2d(0.4, 1.1));
  ASSERT_EQ(jc.rigid_modes.cols(), 2);
  EXPECT_EQ((jc.K * jc.rigid_modes).norm(), 0.0);
  const ModalSolution s = solve(jc);
  EXPECT_EQ(s.rigid_modes, 2);
  EXPECT_EQ(s.omega[0], 0.0);
  EXPECT_EQ(s.omega[1], 0.0);
  EXPECT_GT(s.omega[2], 2.0 * kPi * 20.0);
  EXPECT_LE(s.orthonormality_error, 1e-10);  // angles and deflections: mixed scales in M
}

// Oracle: closed form — the rigid-body block of M is the mass matrix of a double pendulum of
// uniform rods (Spong, Hutchinson & Vidyasagar, "Robot Modeling and Control", §7.4):
// M11 = mL²(5/3 + cos θ2), M12 = mL²(1/3 + cos θ2 / 2), M22 = mL²/3; a single pinned link has
// mL²/3 about its joint.
TEST(JointCoordinate, RigidLinkMassMatchesClosedForm) {
  constexpr double kTolerance = 1e-13;  // Gauss quadrature is exact; rounding only
  const double mL2 = kLinkMass * kLength * kLength;
  const std::string single = R"(
mechanisms: 1
materials: {steel: {E: 2.0e11, rho: 7850}}
sections: {bar: {shape: rectangle, width: 0.01, height: 0.01}}
nodes: {joint1: [0, 0], tip: [0.6, 0.8]}
links: {link1: {from: joint1, to: tip, material: steel, section: bar, elements: 5}}
supports: {joint1: pinned}
)";
  const JointCoordinateModel one = fem::joint_coordinate_model(fem::parse_structure(single));
  EXPECT_NEAR(one.M.coeff(0, 0) / (mL2 / 3.0), 1.0, kTolerance);
  for (const double theta2 : {0.0, 0.5, 2.0}) {
    const JointCoordinateModel jc = fem::joint_coordinate_model(
        fem::parse_structure(testing::two_link_yaml(3)), Eigen::Vector2d(0.3, theta2));
    const int a = jc.links[0].angle, b = jc.links[1].angle;
    EXPECT_NEAR(jc.M.coeff(a, a) / (mL2 * (5.0 / 3.0 + std::cos(theta2))), 1.0, kTolerance);
    EXPECT_NEAR(jc.M.coeff(a, b), mL2 * (1.0 / 3.0 + std::cos(theta2) / 2.0), kTolerance * mL2);
    EXPECT_NEAR(jc.M.coeff(b, b) / (mL2 / 3.0), 1.0, kTolerance);
  }
}

// Oracle: invariants — M symmetric positive definite, K symmetric positive semidefinite with
// exactly the free, spring-less joints as its null space, for a seeded random configuration of a
// three-link chain with a joint spring, a rigid connection and mixed sections.
TEST(JointCoordinate, SymmetricDefiniteOnAThreeLinkChain) {
  const std::string yaml = R"(
mechanisms: 1
materials: {steel: {E: 2.0e11, rho: 7850}, alu: {E: 7.0e10, rho: 2700}}
sections: {bar: {shape: rectangle, width: 0.01, height: 0.01}, tube: {shape: tube, diameter: 0.03, thickness: 0.002}}
nodes: {base: [0, 0], a: [0.5, 0], b: [1.2, 0], tip: [1.5, 0]}
links:
  l1: {from: base, to: a, material: steel, section: bar, elements: 3}
  l2: {from: a, to: b, material: alu, section: tube, elements: 4}
  l3: {from: b, to: tip, material: steel, section: bar, elements: 2}
joints: {ja: {type: revolute, node: a, stiffness: 50}, jb: {type: rigid, node: b}}
supports: {base: pinned}
)";
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const Eigen::Vector3d angles(angle(generator), angle(generator), angle(generator));
  const JointCoordinateModel jc = fem::joint_coordinate_model(fem::parse_structure(yaml), angles);
  const Eigen::MatrixXd K(jc.K), M(jc.M);
  EXPECT_EQ(jc.size(), 2 + 2 * 9);  // θ1, θa; no angle at the rigid connection
  EXPECT_EQ((M - M.transpose()).norm(), 0.0);
  EXPECT_EQ((K - K.transpose()).norm(), 0.0);
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
  const Eigen::VectorXd k = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
  const double rounding = 1e-12 * k.maxCoeff();  // backward-stable eigensolver on ‖K‖
  EXPECT_LE(std::abs(k[0]), rounding);
  EXPECT_GT(k[1], rounding);
  ASSERT_EQ(jc.rigid_modes.cols(), 1);
  EXPECT_EQ(jc.rigid_modes(jc.links[0].angle, 0), 1.0);
}

// Oracle: a second method — a single clamped link (θ1 locked) is the clamped Hermite FE: K and M
// equal the nodal assembly's transverse block (thesis eqs. 3-6, 3-12) entry by entry.
TEST(JointCoordinate, CantileverIsTheClampedHermiteElement) {
  constexpr double kTolerance = 1e-14;  // the same integrals, rounding only
  const fem::Structure s = fem::parse_structure(testing::cantilever_yaml(6));
  const fem::FeModel fe = fem::assemble(s);
  const JointCoordinateModel jc = fem::joint_coordinate_model(s);
  ASSERT_EQ(jc.rigid_modes.cols(), 0);
  // Joint coordinate i ↔ nodal DOF POINT:uy (POINT:w) or POINT:rz (POINT:dw).
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t i = 0; i < jc.names.size(); ++i) {
    std::string name = jc.names[i];
    name = name.ends_with(":dw") ? name.substr(0, name.size() - 3) + ":rz"
                                 : name.substr(0, name.size() - 2) + ":uy";
    const auto at = std::find(fe.dofs.names().begin(), fe.dofs.names().end(), name);
    ASSERT_NE(at, fe.dofs.names().end()) << name;
    t.emplace_back(int(at - fe.dofs.names().begin()), int(i), 1.0);
  }
  Eigen::SparseMatrix<double> P(fe.dofs.size(), jc.size());
  P.setFromTriplets(t.begin(), t.end());
  const Eigen::MatrixXd K = P.transpose() * fe.K * P, M = P.transpose() * fe.M * P;
  EXPECT_LE((Eigen::MatrixXd(jc.K) - K).cwiseAbs().maxCoeff(), kTolerance * K.norm());
  EXPECT_LE((Eigen::MatrixXd(jc.M) - M).cwiseAbs().maxCoeff(), kTolerance * M.norm());
}

// Oracle: closed-form kinematics of the straight chain — a unit θ1 moves the tip by 2L, a unit
// θ2 by L; the rotation of link2's root is θ1 + θ2 + link1's tip slope; joint angles are unit
// functionals.
TEST(JointCoordinate, FunctionalsOfJointMotions) {
  const JointCoordinateModel jc =
      fem::joint_coordinate_model(fem::parse_structure(testing::two_link_yaml(2)));
  const int a = jc.links[0].angle, b = jc.links[1].angle;
  const Eigen::VectorXd tip(jc.functional("tip:uy"));
  EXPECT_DOUBLE_EQ(tip[a], 2.0 * kLength);
  EXPECT_DOUBLE_EQ(tip[b], kLength);
  EXPECT_EQ(Eigen::VectorXd(jc.functional("tip:ux")).norm(), 0.0);
  const Eigen::VectorXd root2(jc.functional("link2@0:rz"));
  EXPECT_EQ(root2[a], 1.0);
  EXPECT_EQ(root2[b], 1.0);
  EXPECT_EQ(root2[jc.links[0].deflection + 3], 1.0);  // link1's tip slope
  EXPECT_EQ(root2.sum(), 3.0);
  EXPECT_EQ(Eigen::VectorXd(jc.functional("joint2:rz"))[b], 0.0);  // link1's end, unreleased
  EXPECT_EQ(Eigen::VectorXd(jc.functional("joint2:theta")).sum(), 1.0);
  EXPECT_EQ(Eigen::VectorXd(jc.functional("joint2:theta"))[b], 1.0);
  EXPECT_THROW((void)jc.functional("tip:rx"), InvalidArgument);
  EXPECT_THROW((void)jc.functional("tipp:uy"), InvalidArgument);
  EXPECT_THROW((void)jc.functional("tip"), InvalidArgument);
}

// Oracle: a second method — the shipped 2L2JM example: the joint-coordinate modes at the
// thesis's master DOFs (tip output, joint-1 torque, disturbance at L/6, link 2's rotation at the
// hinge) form a ModalModel equal to the nodal one, up to the sign of each mode, on the first six
// flexible modes (all below the first axial mode of the nodal model, which decouples when
// straight).
TEST(JointCoordinate, ShippedExampleGivesTheNodalModalModel) {
  constexpr double kFrequencyTolerance = 1e-8;
  constexpr double kRowTolerance = 1e-7;  // eigenvector rounding ~ε·‖K‖/gap
  const char* root = std::getenv("QUELL_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const fem::Structure s =
      fem::read_structure(std::string(root) + "/examples/two_link/structure.yaml");
  const std::vector<std::string> dofs{"tip:uy", "joint1:rz", "disturbance:uy", "link2@0:rz"};
  const fem::FeModel fe = fem::assemble(s);
  const ModalModel nodal = modal_model(modal_analysis(fe, {.modes = 8}), fe.dofs, dofs);
  const JointCoordinateModel jc = fem::joint_coordinate_model(s);
  // Shift-invert Lanczos: the joint-coordinate M is ill-conditioned (cond ≈ 9·10⁹ here, 3·10⁸
  // diagonally scaled: θ·x nearly lies in the clamped Hermite space), which costs the dense
  // Cholesky-based solver ~ε·cond (1.7e-7 measured); factoring K − σM does not suffer from it.
  const ModalSolution solution =
      modal_analysis(jc.K, jc.M, jc.rigid_modes, {.modes = 8, .method = EigenMethod::sparse});
  ASSERT_TRUE(solution.converged);
  Eigen::MatrixXd rows(Eigen::Index(dofs.size()), solution.Z.cols());
  for (std::size_t i = 0; i < dofs.size(); ++i)
    rows.row(Eigen::Index(i)) = Eigen::VectorXd(jc.functional(dofs[i])).transpose() * solution.Z;
  const ModalModel joint(solution.omega, dofs, rows);
  ASSERT_EQ(joint.rigid_modes(), 2);
  double worst_frequency = 0.0, worst_row = 0.0;
  for (Eigen::Index k = 2; k < 8; ++k) {
    worst_frequency =
        std::max(worst_frequency, std::abs(joint.omega()[k] / nodal.omega()[k] - 1.0));
    EXPECT_NEAR(joint.omega()[k] / nodal.omega()[k], 1.0, kFrequencyTolerance) << "mode " << k + 1;
    const Eigen::VectorXd a = nodal.rows().col(k), b = joint.rows().col(k);
    const double sign = a.dot(b) < 0.0 ? -1.0 : 1.0;
    const double row = (a - sign * b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
    worst_row = std::max(worst_row, row);
    EXPECT_LE(row, kRowTolerance) << "mode " << k + 1;
  }
  std::cout << fmt::format("shipped example: max rel. frequency diff {:.2e}, master rows {:.2e}\n",
                           worst_frequency, worst_row);
}

// Oracle: the contract — structures that are not a planar serial chain are rejected.
TEST(JointCoordinate, RejectsWhatIsNotAChain) {
  std::string masses = testing::two_link_yaml(2) + "masses: [{at: tip, mass: 0.1}]\n";
  EXPECT_THROW((void)fem::joint_coordinate_model(fem::parse_structure(masses)), InvalidArgument);
  EXPECT_THROW((void)fem::joint_coordinate_model(fem::parse_structure(testing::two_link_yaml(2)),
                                                 Eigen::Vector3d(0, 0, 0)),
               InvalidArgument);
  std::string undeclared = testing::two_link_yaml(2);
  undeclared.replace(undeclared.find("mechanisms: 2"), 13, "mechanisms: 1");
  EXPECT_THROW((void)fem::joint_coordinate_model(fem::parse_structure(undeclared)), FileError);
}

}  // namespace
}  // namespace quell
