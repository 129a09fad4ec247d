// Joint variables, poses and forward kinematics (docs/structure-format.md `joint_variables`):
// the 2L2JM written as a chain against today's bent models, positions against hand-computed
// ones, and every bad pose's message; locked and free joints (quell/fem/joint_state.hpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <string>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/joint_state.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell_test/structures.hpp"

namespace quell::fem {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;
// Same model, nodes placed by cos/sin of the same angle in two ways (printed with 17 digits vs
// composed rotations): frequencies agree to the eigensolver's rounding, far inside the 1e-9 of
// the task.
constexpr double kSameModel = 1e-9;
// Positions composed of a few rotations of O(1) vectors: a few ulps.
constexpr double kPosition = 1e-14;

// The 2L2JM of quell_test/structures.hpp written as a chain: the tip in the frame of q2.
std::string two_link_chain_yaml(int elements) {
  std::string yaml = testing::two_link_yaml(elements);
  const std::string tip = "tip: [2, 0]", nodes = "nodes:";
  yaml.replace(yaml.find(tip), tip.size(), "tip: {frame: q2, at: [1, 0]}");
  yaml.replace(yaml.find(nodes), nodes.size(),
               "joint_variables:\n"
               "  q2: {type: revolute, origin: [1, 0], range: [-90deg, 90deg], joint: joint2}\n"
               "nodes:");
  return yaml;
}

// The generalized eigenvalues ω² of K φ = ω² M φ (dense; a second method to quell's modal
// analysis, which the fem module does not depend on).
Eigen::VectorXd squared_frequencies(const FeModel& fe) {
  const Eigen::MatrixXd K(fe.K), M(fe.M);
  return Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(K, M, Eigen::EigenvaluesOnly)
      .eigenvalues();
}

// Oracle: today's bent models — the 2L2JM drawn with link 2 at θ2 (the nodal models of
// tests/fem/test_joint_coordinate.cpp) — have the frequencies of the chain at pose q2 = θ2.
TEST(ForwardKinematics, TwoLinkChainReproducesTheBentModels) {
  const Structure chain = parse_structure(two_link_chain_yaml(12));
  for (const double degrees : {0.0, 30.0, 60.0, 90.0}) {
    const Pose pose = parse_pose(chain, fmt::format("q2={}deg", degrees));
    const Eigen::VectorXd posed = squared_frequencies(assemble(structure_at_pose(chain, pose)));
    const Eigen::VectorXd bent = squared_frequencies(
        assemble(parse_structure(testing::bent_two_link_yaml(12, degrees * kPi / 180.0))));
    ASSERT_EQ(posed.size(), bent.size());
    for (Eigen::Index k = 2; k < posed.size(); ++k)  // 0, 1: the two rigid-body modes
      EXPECT_NEAR(std::sqrt(posed(k) / bent(k)), 1.0, kSameModel) << degrees << " deg, mode " << k;
  }
}

// Oracle: the file's own pose places the nodes where the frames say (hand-computed), and
// structure_at_pose without a pose changes nothing.
TEST(ForwardKinematics, PlaneChainAtHandComputedPositions) {
  const Structure chain = parse_structure(two_link_chain_yaml(2));
  EXPECT_LE((chain.nodes[2].position - Eigen::Vector3d(2, 0, 0)).norm(), kPosition);
  const Structure bent = structure_at_pose(chain, parse_pose(chain, "q2=1.5707963267948966"));
  EXPECT_LE((bent.nodes[2].position - Eigen::Vector3d(1, 1, 0)).norm(), kPosition);
  EXPECT_EQ(bent.joint_variables[0].value, kPi / 2);
  const Structure same = structure_at_pose(chain, {});
  for (std::size_t i = 0; i < chain.nodes.size(); ++i)
    EXPECT_EQ(same.nodes[i].position, chain.nodes[i].position);
}

// A 3D chain: q1 yaws about z, q2 pitches about the turned y, q4 slides along the pitched x.
const std::string kSpaceChain = R"(
dimension: 3d
materials: {steel: {E: 2.0e11, rho: 7850}}
sections: {bar: {shape: rectangle, width: 0.02, height: 0.01}}
joint_variables:
  q1: {type: revolute, origin: [0, 0, 0.5], axis: [0, 0, 1], range: [-180deg, 180deg]}
  q2: {type: revolute, parent: q1, origin: [0.2, 0, 0.3], axis: [0, 1, 0], range: [-1, 1],
       joint: shoulder}
  q4: {type: prismatic, parent: q2, origin: [0.1, 0, 0], axis: [1, 0, 0], range: [0, 0.5],
       value: 0.05}
nodes:
  base: [0, 0, 0]
  column: {frame: q1, at: [0, 0, 0]}
  elbow: {frame: q1, at: [0.2, 0, 0.3]}
  tip: {frame: q4, at: [0.4, 0, 0]}
links:
  column: {from: base, to: column, material: steel, section: bar, elements: 2}
  boom: {from: column, to: elbow, material: steel, section: bar, elements: 2}
  arm: {from: elbow, to: tip, material: steel, section: bar, elements: 2, up: [0, 0, 1]}
joints:
  shoulder: {type: revolute, node: elbow, stiffness: 1.0e4}
supports: {base: fixed}
lateral_axis: {frame: q1, axis: [0, 1, 0]}
)";

// Oracle: positions, the arm's up vector and the shoulder's axis composed by hand.
// At q1 = 90°, q2 = 30°, q4 = 0.25: tip = [0,0,0.5] + Rz(90°)([0.2,0,0.3] + Ry(30°)[0.75,0,0]),
// Ry(θ)x̂ = (cos θ, 0, −sin θ), Rz(90°)(x, y, z) = (−y, x, z).
TEST(ForwardKinematics, SpaceChainAtHandComputedPositions) {
  const Structure s = parse_structure(kSpaceChain);
  const double reach = 0.1 + 0.05 + 0.4;  // at the file's pose q4 = 0.05
  EXPECT_LE((s.nodes[3].position - Eigen::Vector3d(0.2 + reach, 0, 0.8)).norm(), kPosition);
  const Structure posed = structure_at_pose(s, parse_pose(s, "q1=90deg,q2=30deg,q4=0.25"));
  const double c = std::cos(kPi / 6), sn = std::sin(kPi / 6);
  EXPECT_LE((posed.nodes[3].position - Eigen::Vector3d(0, 0.2 + 0.75 * c, 0.8 - 0.75 * sn)).norm(),
            kPosition);
  EXPECT_LE((posed.nodes[2].position - Eigen::Vector3d(0, 0.2, 0.8)).norm(), kPosition);
  // up = Rz(90°) Ry(30°) ẑ, Ry(θ)ẑ = (sin θ, 0, cos θ)
  EXPECT_LE((posed.links[2].up - Eigen::Vector3d(0, sn, c)).norm(), kPosition);
  // the shoulder turns about Rz(90°) ŷ = −x̂
  EXPECT_LE((posed.joints[0].axis - Eigen::Vector3d(-1, 0, 0)).norm(), kPosition);
  EXPECT_NO_THROW((void)assemble(posed));
}

// Oracle: a lateral axis written in the frame of q1 turns with it, Rz(θ)ŷ = (−sin θ, cos θ, 0),
// whatever the joints after q1 do; one in global axes stays.
TEST(ForwardKinematics, LateralAxisTurnsWithItsFrame) {
  const Structure s = parse_structure(kSpaceChain);
  EXPECT_LE((s.lateral_axis - Eigen::Vector3d::UnitY()).norm(), kPosition);
  const Structure posed = structure_at_pose(s, parse_pose(s, "q1=30deg,q2=0.5,q4=0.25"));
  EXPECT_LE((posed.lateral_axis - Eigen::Vector3d(-std::sin(kPi / 6), std::cos(kPi / 6), 0)).norm(),
            kPosition);
  std::string text = kSpaceChain;
  const std::string framed = "{frame: q1, axis: [0, 1, 0]}";
  text.replace(text.find(framed), framed.size(), "[0, 1, 0]");
  const Structure global = parse_structure(text);
  EXPECT_EQ(structure_at_pose(global, parse_pose(global, "q1=30deg")).lateral_axis,
            Eigen::Vector3d::UnitY());
}

std::string pose_error(const Structure& s, const std::string& text) {
  try {
    (void)structure_at_pose(s, parse_pose(s, text));
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "no error";
}

// Oracle: the contract of parse_pose / check_pose — one message naming the joint, the value
// and the range.
TEST(ForwardKinematics, BadPoses) {
  const Structure s = parse_structure(kSpaceChain);
  EXPECT_THAT(pose_error(s, "q2=100deg"),
              AllOf(HasSubstr("q2 = 100 deg"), HasSubstr("outside its range"),
                    HasSubstr("[-57.29577951 deg, 57.29577951 deg]")));
  EXPECT_THAT(pose_error(s, "q4=0.6"), AllOf(HasSubstr("q4 = 0.6 m"), HasSubstr("[0 m, 0.5 m]")));
  EXPECT_THAT(pose_error(s, "q3=0.1"), AllOf(HasSubstr("unknown joint 'q3'"),
                                             HasSubstr("did you mean"), HasSubstr("q1, q2, q4")));
  EXPECT_THAT(pose_error(s, "q2=abc"), AllOf(HasSubstr("pose: q2"), HasSubstr("'abc'")));
  EXPECT_THAT(pose_error(s, "q2"), HasSubstr("expected NAME=VALUE"));
  EXPECT_THAT(pose_error(s, "q2=0.1,"), HasSubstr("expected NAME=VALUE"));
  EXPECT_THAT(pose_error(s, "q4=10deg"),
              HasSubstr("q4: a prismatic joint's extension is in metres"));
  EXPECT_THAT(pose_error(s, "q1=0,q1=1"), HasSubstr("'q1' is given twice"));
  EXPECT_THAT(pose_error(s, "q2=nan"), HasSubstr("'nan'"));
  Pose programmatic;
  programmatic.values["q2"] = std::nan("");
  EXPECT_THROW((void)structure_at_pose(s, programmatic), InvalidArgument);
}

// Oracle: the contract of structure_at_pose — a pose that makes a link vanish names the link.
TEST(ForwardKinematics, PoseThatCollapsesALink) {
  std::string text = kSpaceChain;
  text.replace(text.find("at: [0.4, 0, 0]"), 15, "at: [-0.2, 0, 0]");
  const Structure s = parse_structure(text);  // q4 = 0.05: arm from elbow 0.05 m long
  EXPECT_THAT(pose_error(s, "q4=0.1"),
              AllOf(HasSubstr("link 'arm'"), HasSubstr("zero length"), HasSubstr("q4=0.1 m")));
}

std::string read_error(const std::string& from, const std::string& to) {
  std::string text = kSpaceChain;
  text.replace(text.find(from), from.size(), to);
  try {
    (void)parse_structure(text, "arm.yaml");
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

// Oracle: the reader's message format "FILE:LINE:COLUMN: FIELD: what" on hand-made bad files.
TEST(ForwardKinematics, BadJointVariables) {
  EXPECT_THAT(read_error("value: 0.05", "value: 0.7"),
              AllOf(HasSubstr("arm.yaml:10:"), HasSubstr("joint_variables.q4.value"),
                    HasSubstr("0.7 m is outside the range [0 m, 0.5 m]")));
  EXPECT_THAT(
      read_error("parent: q1,", "parent: q3,"),
      AllOf(HasSubstr("joint_variables.q2.parent"), HasSubstr("unknown joint variable 'q3'")));
  EXPECT_THAT(read_error("{frame: q4, at", "{frame: q5, at"),
              AllOf(HasSubstr("nodes.tip.frame"), HasSubstr("unknown joint variable 'q5'")));
  EXPECT_THAT(read_error("range: [0, 0.5]", "range: [0.5, 0]"), HasSubstr("lower 0.5 m is above"));
  EXPECT_THAT(read_error("range: [0, 0.5]", "range: [0, 5deg]"),
              HasSubstr("extension is in metres"));
  EXPECT_THAT(read_error("type: prismatic", "type: prismatc"),
              HasSubstr("did you mean 'prismatic'"));
  EXPECT_THAT(
      read_error("origin: [0.2, 0, 0.3]", "origin: [0.2, 0, 0.4]"),
      AllOf(HasSubstr("joint_variables.q2.joint"), HasSubstr("not at the variable's origin")));
  EXPECT_THAT(read_error("{frame: q1, axis", "{frame: q7, axis"),
              AllOf(HasSubstr("lateral_axis.frame"), HasSubstr("unknown joint variable 'q7'")));
  EXPECT_THAT(read_error("axis: [0, 1, 0]}", "axis: [0, 0, 0]}"),
              AllOf(HasSubstr("lateral_axis.axis"), HasSubstr("must be non-zero")));
  EXPECT_THAT(read_error("stiffness: 1.0e4}", "stiffness: 1.0e4, axis: [0, 0, 1]}"),
              AllOf(HasSubstr("joints.shoulder.axis"), HasSubstr("differs from the axis")));
}

// Oracle: the 2L2JM with joint 2 locked is one straight 2 m beam pinned at joint 1: the
// pinned-free Euler–Bernoulli frequencies f = (βL)²/(2πL²)·√(EI/ρA), βL the roots of
// tan βL = tanh βL (Blevins, "Formulas for natural frequency and mode shape", Table 8-1); with
// joint 2 free it is the file's model (two rigid-body modes).
TEST(JointState, LockedTwoLinkIsAPinnedFreeBeam) {
  constexpr double kMesh = 1e-4;  // 40 Hermite elements over 2 m: the first four to ~1e-6
  const Structure chain = parse_structure(two_link_chain_yaml(20));
  const Structure locked = with_free_joints(chain, {});
  EXPECT_EQ(locked.mechanisms, 1);
  const Eigen::VectorXd w2 = squared_frequencies(assemble(locked));
  const double L = 2.0, EI = testing::kE * testing::kInertia, rhoA = testing::kRho * testing::kArea;
  const double beta_L[] = {3.926602312047919, 7.068582745628732, 10.21017612281303,
                           13.35176877775662};
  for (int k = 0; k < 4; ++k) {
    const double exact = beta_L[k] * beta_L[k] / (L * L) * std::sqrt(EI / rhoA);  // rad/s
    EXPECT_NEAR(std::sqrt(w2(k + 1)) / exact, 1.0, kMesh) << "mode " << k + 2;
  }
  const Structure free = with_free_joints(chain, {"q2"});
  EXPECT_EQ(free.mechanisms, 2);
  EXPECT_EQ(squared_frequencies(assemble(free)), squared_frequencies(assemble(chain)));
}

std::string free_joints_error(const Structure& s, const std::vector<std::string>& free) {
  try {
    (void)with_free_joints(s, free);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "no error";
}

// Oracle: the contract of with_free_joints — each bad name is one message naming it.
TEST(JointState, BadNames) {
  const Structure s = parse_structure(kSpaceChain);
  EXPECT_THAT(free_joints_error(s, {"q3"}),
              AllOf(HasSubstr("unknown joint 'q3'"), HasSubstr("did you mean 'q2'")));
  EXPECT_THAT(free_joints_error(s, {"q1"}), HasSubstr("'q1' turns no hinge"));
  EXPECT_THAT(free_joints_error(s, {"q2", "q2"}), HasSubstr("'q2' is given twice"));
}

}  // namespace
}  // namespace quell::fem
