// DOF map: named points, stations, hinge double nodes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"

namespace quell::fem {
namespace {

const char* kTwoLinkStructure = R"(
mechanisms: 2
materials: {steel: {E: 2.0e11, rho: 7850}}
sections: {bar: {shape: rectangle, width: 0.01, height: 0.01}}
nodes: {joint1: [0, 0], joint2: [1, 0], tip: [2, 0]}
links:
  link1: {from: joint1, to: joint2, material: steel, section: bar, elements: 4}
  link2: {from: joint2, to: tip, material: steel, section: bar, elements: 4}
joints: {hinge: {type: revolute, node: joint2}}
supports: {joint1: pinned}
points: {actuator: link1@L/6}
masses: [{at: tip, mass: 0.1, inertia: 1e-4}]
)";

// Oracle: counting by hand — 3 structure nodes + 3 + 3 interior nodes (the station L/6 splits
// link1's 4 elements into shares 1 and 3), 3 DOFs each, one extra rotation for link2 at the
// hinge, 2 fixed at the pin.
TEST(DofMap, CountsAndNamesTheDoubleNode) {
  const FeModel fe = assemble(parse_structure(kTwoLinkStructure));
  const int mesh_nodes = 3 + 3 + 3;
  EXPECT_EQ(fe.dofs.size(), 3 * mesh_nodes + 1 - 2);
  EXPECT_EQ(fe.elements.size(), 8u);
  const auto& names = fe.dofs.names();
  EXPECT_NE(std::find(names.begin(), names.end(), "link2@0:rz"), names.end());
  // joint2:rz (link1's rotation) and link2@0:rz (link2's own) are different DOFs.
  const Eigen::SparseVector<double> a = fe.dofs.functional("hinge:rz");
  const Eigen::SparseVector<double> b = fe.dofs.functional("link2@0:rz");
  EXPECT_EQ(a.nonZeros(), 1);
  EXPECT_EQ(b.nonZeros(), 1);
  EXPECT_NE(a.innerIndexPtr()[0], b.innerIndexPtr()[0]);
  EXPECT_EQ(fe.dofs.functional("joint1:ux").nonZeros(), 0);  // fixed
  EXPECT_EQ(fe.dofs.functional("actuator:rz").nonZeros(), 1);
  EXPECT_EQ(fe.dofs.functional("link1@L/6:uy").nonZeros(), 1);
}

TEST(DofMap, BadAddressesNameTheProblem) {
  const FeModel fe = assemble(parse_structure(kTwoLinkStructure));
  EXPECT_THAT(
      [&] { (void)fe.dofs.functional("tipp:uy"); },
      ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("did you mean 'tip'")));
  EXPECT_THAT([&] { (void)fe.dofs.functional("tip:uz"); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("unknown component")));
  EXPECT_THAT([&] { (void)fe.dofs.functional("link2@L/3:uy"); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("not a mesh node")));
}

// Oracle: the rigid-body kinematics by hand — the two mechanisms are a rotation of both links
// about joint 1 and a rotation of link2 about the hinge; both leave joint 1 fixed.
TEST(DofMap, RigidModesOfTheMechanism) {
  const FeModel fe = assemble(parse_structure(kTwoLinkStructure));
  ASSERT_EQ(fe.rigid_modes.cols(), 2);
  EXPECT_LE((fe.K * fe.rigid_modes).norm(), 1e-9 * fe.K.norm() * fe.rigid_modes.norm());
  // The tip moves in y only (small rotations of a straight arm along x).
  const Eigen::RowVectorXd tip_x = fe.dofs.functional("tip:ux").transpose() * fe.rigid_modes;
  EXPECT_LE(tip_x.norm(), 1e-12 * fe.rigid_modes.norm());
}

}  // namespace
}  // namespace quell::fem
