// quell's own 5-DOF arm (examples/five_dof_arm/arm.yaml), calibrated to thesis Table 2.2 (fixed
// base and joints), predicts without refitting the thesis's other analysis of the same arm:
// section 3.5 / Appendix J.3, the base free to move vertically and joints 2 and 3 free (ANSYS
// MPC184 revolute joints of zero stiffness). Its agreement with Table J.3 is asserted where there
// is agreement (out of the plane) and reported where there is none (in the plane), against
// Table J.3 (examples/five_dof/fivedof_modes.csv): the frequencies of the modes paired by
// MAC at the DOFs whose meaning the data give — DOF 1 base vertical, DOF 3 end-effector vertical,
// DOF 6 and DOF 7 the rotations of joints 2 and 3 (the actuated joints: Appendix M's B columns).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_assurance.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/mode_classification.hpp"
#include "quell_test/example_paths.hpp"

namespace quell {
namespace {

// Section 3.5's analysis of the arm of Table 2.2: the base guided (free only in uz), hinges 2 and
// 3 free (no stiffness): `mechanisms` rigid-body modes (the swing arm's open chain: 3).
fem::Structure free_base_free_joints(fem::Structure s, int mechanisms = 3) {
  for (fem::Support& support : s.supports) {
    support.fixed.fill(true);
    support.fixed[std::size_t(fem::Component::uz)] = false;
  }
  for (fem::Joint& j : s.joints)
    if (j.name == "hinge2" || j.name == "hinge3") j.stiffness = 0.0;
  s.mechanisms = mechanisms;
  return s;
}

// The rows of the modes at the four DOFs of Table J.3 with a known meaning: base:uz, ee:uz and the
// relative rotations of joints 2 and 3 about y (the released swing arm's own rotation against the
// node's at the shoulder; the elbow's against the swing arm's at the elbow).
Matrix thesis_dof_rows(const fem::FeModel& fe, const Matrix& Z) {
  auto row = [&](const std::string& a, const std::string& b = "") {
    Eigen::VectorXd f = Eigen::VectorXd(fe.dofs.functional(a));
    if (!b.empty()) f -= Eigen::VectorXd(fe.dofs.functional(b));
    return Eigen::RowVectorXd(f.transpose() * Z);
  };
  Matrix rows(4, Z.cols());
  rows.row(0) = row("base:uz");
  rows.row(1) = row("ee:uz");
  rows.row(2) = row("swing@0:ry", "shoulder:ry");
  rows.row(3) = row("elbow:ry", "swing@L:ry");
  return rows;
}

double hz(double omega) { return omega / (2 * std::numbers::pi); }

// The prediction of Table J.3 by `file` with the base and hinges 2, 3 freed (`mechanisms` zero
// modes): the lateral modes asserted against the thesis's modes 3, 5, 8, 12 within 0.2 %, the
// in-plane ones (quell's j-th vertical mode against the thesis's mode thesis_in_plane[j]) reported
// as the test's properties NAME_in_plane_J_hz, _thesis_hz, _mac (ctest --output-on-failure / the
// XML report), not pinned — numbers taken from this code would be no oracle. Returns quell's
// kinds of its modes.
std::vector<ModeKind> predict_table_j3(const std::string& name, const std::string& file,
                                       int mechanisms,
                                       const std::vector<Eigen::Index>& thesis_in_plane) {
  const fem::Structure s =
      free_base_free_joints(fem::read_structure(testing::example(file)), mechanisms);
  const fem::FeModel fe = fem::assemble(s);
  const ModalSolution modes = modal_analysis(fe, {.modes = 16});
  EXPECT_EQ(modes.rigid_modes, mechanisms);
  const ModalModel thesis = read_modal_table(
      testing::example("five_dof/fivedof_modes.csv"),
      {.dofs = {{"dof1", "dof1"}, {"dof3", "dof3"}, {"dof6", "dof6"}, {"dof7", "dof7"}}});
  std::vector<ModeKind> kinds;
  for (const ModeClass& c : classify_modes(fe, modes)) kinds.push_back(c.kind);
  std::vector<Eigen::Index> lateral, vertical;
  for (Eigen::Index k = modes.rigid_modes; k < modes.omega.size(); ++k) {
    if (kinds[std::size_t(k)] == ModeKind::lateral) lateral.push_back(k);
    if (kinds[std::size_t(k)] == ModeKind::vertical) vertical.push_back(k);
  }
  const std::vector<Eigen::Index> thesis_lateral{2, 4, 7, 11};
  EXPECT_GE(lateral.size(), 4u);
  EXPECT_GE(vertical.size(), thesis_in_plane.size());
  if (lateral.size() < 4u || vertical.size() < thesis_in_plane.size()) return kinds;
  for (std::size_t i = 0; i < thesis_lateral.size(); ++i)
    EXPECT_NEAR(modes.omega(lateral[i]) / thesis.omega()(thesis_lateral[i]), 1.0, 2e-3)
        << name << " lateral " << i + 1 << ": " << hz(modes.omega(lateral[i])) << " Hz";
  for (std::size_t i = 0; i < thesis_in_plane.size(); ++i) {
    const Eigen::Index ours = vertical[i], theirs = thesis_in_plane[i];
    const Matrix mac =
        modal_assurance(Matrix(thesis.rows().col(theirs)), thesis_dof_rows(fe, modes.Z.col(ours)));
    const std::string mode = name + "_in_plane_" + std::to_string(i + 1);
    ::testing::Test::RecordProperty(mode + "_hz", std::to_string(hz(modes.omega(ours))));
    ::testing::Test::RecordProperty(mode + "_thesis_hz",
                                    std::to_string(hz(thesis.omega()(theirs))));
    ::testing::Test::RecordProperty(mode + "_mac", std::to_string(mac(0, 0)));
  }
  return kinds;
}

// Oracle: Table J.3 (thesis Appendix J, the ANSYS modes of section 3.5). The swing arm's
// (arm.yaml) agreement:
// - rigid-body modes: 3 (base vertical, joints 2 and 3); the thesis has 2 (0 and 0.126 Hz) and
//   a 9.445 Hz mode 4 it calls its 3rd rigid mode (Appendix B);
// - out of the plane: the four lateral modes, which the freed motions (uz, rotations about y)
//   do not reach, against the thesis's modes 3, 5, 8, 12 (rows at the four in-plane DOFs
//   ≤ 0.13; the continuation of Table 2.2's lateral ones): within 0.2 % (measured +0.08, +0.07,
//   +0.18, +0.09 %);
// - in the plane: quell's first three vertical modes (21.8, 35.3, 111.8 Hz; an in-plane ball-screw
//   mode at 59.8 Hz between them) against the thesis's in-plane modes 6, 7, 9 (24.7, 35.9,
//   53.6 Hz; its mode 4 has no counterpart): −11.6 %, −1.6 %, +108.7 %, and the shapes do not agree
//   (MAC at the four DOFs 0.05, 0.34, 0.12): the thesis's joint-2 rotation is large in its
//   flexible modes, quell's small — the model's free joints are not those of the ANSYS assembly
//   (the next test, and examples/five_dof_arm/README.md).
TEST(FiveDofArm, PredictsTheFreeBaseFreeJointsCase) {
  predict_table_j3("swing_arm", "five_dof_arm/arm.yaml", 3, {5, 6, 8});
}

// Oracle: Table J.3, as above. The parallelogram (arm_parallelogram.yaml, calibrated to Table 2.2
// alone) has J.3's two zero modes and a counterpart of its mode 4 (9.445 Hz, the upper arm turning
// against the loop): the in-plane modes reported are quell's first four vertical ones against the
// thesis's modes 4, 6, 7, 9. Asserted besides the lateral modes: the kinds of the first six
// flexible modes in J.3's order, lateral L / in-plane V by the thesis's rows at DOF 1, 3, 6, 7
// (in-plane modes reach 0.52 or more there, lateral ones at most 0.13): L V L V V L.
TEST(FiveDofArm, ParallelogramPredictsTheFreeBaseFreeJointsCase) {
  const std::vector<ModeKind> kinds =
      predict_table_j3("parallelogram", "five_dof_arm/arm_parallelogram.yaml", 2, {3, 5, 6, 8});
  const ModalModel thesis = read_modal_table(testing::example("five_dof/fivedof_modes.csv"));
  for (Eigen::Index k = 2; k < 8; ++k) {
    double in_plane = 0.0;
    for (const Eigen::Index dof : {0, 2, 5, 6})
      in_plane = std::max(in_plane, std::abs(thesis.rows()(dof, k)));
    ASSERT_TRUE(in_plane > 0.5 || in_plane < 0.15) << "thesis mode " << k + 1;
    ASSERT_GT(kinds.size(), std::size_t(k));
    EXPECT_EQ(kinds[std::size_t(k)], in_plane > 0.5 ? ModeKind::vertical : ModeKind::lateral)
        << "mode " << k + 1;
  }
}

// Why the in-plane modes differ. Oracle: Table J.3 and the kinematics of an open chain.
// - Table J.3's mode 2 (0.126 Hz, the thesis's only joint mechanism) moves the mid upper arm and
//   the end effector vertically by the same amount (DOF 2 = DOF 3 = 0.24) with every upper-arm
//   rotation 0 (DOF 4, 6, 8) and unlike the base (DOF 1 = −0.06): the upper arm translates
//   vertically without rotating, the coupler motion of a parallelogram (four-bar) linkage.
// - quell's free-joint mechanisms (base uz, hinges 2 and 3 about y, an open chain whose swing arm
//   stands vertical) cannot do that: to first order, a motion of theirs that does not rotate the
//   upper arm turns hinges 2 and 3 by opposite angles, which moves the elbow horizontally only,
//   so the end effector moves vertically with the base (ee:uz − base:uz = 0).
TEST(FiveDofArm, TableJ3JointMechanismIsBeyondAnOpenChain) {
  // the default DOF columns: dof1 … dof8, in file order
  const ModalModel thesis = read_modal_table(testing::example("five_dof/fivedof_modes.csv"));
  const Matrix& rows = thesis.rows();  // DOFs × modes
  EXPECT_EQ(rows(1, 1), rows(2, 1));   // mode 2: mid upper arm = end effector
  EXPECT_GT(rows(2, 1) - rows(0, 1), 0.25);
  for (const Eigen::Index rotation : {3, 5, 7}) EXPECT_EQ(rows(rotation, 1), 0.0);
  const fem::Structure s =
      free_base_free_joints(fem::read_structure(testing::example("five_dof_arm/arm.yaml")));
  const fem::FeModel fe = fem::assemble(s);
  const ModalSolution modes = modal_analysis(fe, {.modes = 3});
  ASSERT_EQ(modes.rigid_modes, 3);
  const Matrix R = modes.Z.leftCols(3);  // the mechanisms, M-orthonormal
  const auto row = [&](const std::string& address) {
    return Eigen::RowVectorXd(Eigen::VectorXd(fe.dofs.functional(address)).transpose() * R);
  };
  const Eigen::RowVectorXd lift = row("ee:uz") - row("base:uz");
  const Eigen::RowVectorXd tilt =
      row("elbow:ry");  // the upper arm's rotation (hinge 3 frees the swing arm)
  // the mechanisms that do not tilt the upper arm: the null space of `tilt` (2 of 3)
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(tilt), Eigen::ComputeFullV);
  const Eigen::MatrixXd level = svd.matrixV().rightCols(2);
  EXPECT_LT((lift * level).norm(), 1e-9 * lift.norm());
}

// The parallelogram's mechanisms are Table J.3's. Oracle: Table J.3 and the kinematics of a
// parallelogram linkage.
// - Table J.3 has two zero modes (modes 1 and 2), both with every upper-arm rotation 0 (DOF 4, 6,
//   8) and the mid upper arm moving with the end effector (DOF 2 = DOF 3), one of them lifting the
//   end effector against the base (mode 2: DOF 3 − DOF 1 = 0.30).
// - arm_parallelogram.yaml with the same free base and joints: the four-bar (column, swing arm,
//   upper arm, rod) leaves one joint mechanism, so two zero modes; its coupler, the upper arm,
//   translates without rotating, perpendicular to the swing arm (0.6, 0, 0.8): relative to the
//   base, the elbow moves along (0.8, 0, −0.6), and the mid arm and the end effector as the elbow.
TEST(FiveDofArm, ParallelogramHasTableJ3sMechanisms) {
  const ModalModel thesis = read_modal_table(testing::example("five_dof/fivedof_modes.csv"));
  const Matrix& rows = thesis.rows();  // DOFs × modes
  for (const Eigen::Index mode : {0, 1}) {
    EXPECT_EQ(rows(1, mode), rows(2, mode));
    for (const Eigen::Index rotation : {3, 5, 7}) EXPECT_EQ(rows(rotation, mode), 0.0);
  }
  EXPECT_GT(thesis.omega()(2), 10.0 * thesis.omega()(1));  // mode 3 is flexible (52 vs 0.79 rad/s)
  const fem::Structure s = free_base_free_joints(
      fem::read_structure(testing::example("five_dof_arm/arm_parallelogram.yaml")), 2);
  const fem::FeModel fe = fem::assemble(s);
  const ModalSolution modes = modal_analysis(fe, {.modes = 3});
  ASSERT_EQ(modes.rigid_modes, 2);
  const Matrix R = modes.Z.leftCols(2);  // the mechanisms, M-orthonormal
  const auto row = [&](const std::string& address) {
    return Eigen::RowVectorXd(Eigen::VectorXd(fe.dofs.functional(address)).transpose() * R);
  };
  const double scale = row("ee:uz").norm();
  EXPECT_LT(row("elbow:ry").norm(), 1e-9 * scale);  // the upper arm does not rotate
  EXPECT_LT((row("mid_arm:uz") - row("ee:uz")).norm(), 1e-9 * scale);
  const Eigen::RowVectorXd lift = row("ee:uz") - row("base:uz");
  EXPECT_GT(lift.norm(), 0.1 * scale);
  const Eigen::RowVectorXd dx = row("elbow:ux") - row("base:ux");
  const Eigen::RowVectorXd dz = row("elbow:uz") - row("base:uz");
  const Eigen::RowVectorXd along = 0.8 * dx - 0.6 * dz, across = 0.6 * dx + 0.8 * dz;
  EXPECT_LT(across.norm(), 1e-9 * along.norm());
}

}  // namespace
}  // namespace quell
