// A closed kinematic loop in the structure format: the parallelogram four-bar linkage (Grübler's
// mobility count, e.g. Uicker, Pennock & Shigley, Theory of Machines and Mechanisms, section 1.8;
// the joint-2 linkage of examples/five_dof_arm/arm_parallelogram.yaml) as pinned frame links.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"

namespace quell {
namespace {

// Ground pins a (0, 0) and b (0.4, 0); crank a→c and rocker b→e parallel, along (0.6, 0.8) with
// length 0.5; the coupler c→e; hinges at c and e.
constexpr const char* kFourBar = R"(
dimension: 2d
mechanisms: 1
materials:
  steel: {E: 2.0e11, rho: 7850}
sections:
  bar: {A: 1.0e-4, I: 1.0e-8}
nodes:
  a: [0, 0]
  b: [0.4, 0]
  c: [0.3, 0.4]
  e: [0.7, 0.4]
links:
  crank: {from: a, to: c, material: steel, section: bar, elements: 4}
  rocker: {from: b, to: e, material: steel, section: bar, elements: 4}
  coupler: {from: c, to: e, material: steel, section: bar, elements: 4}
joints:
  hinge_c: {type: revolute, node: c, release: [coupler]}
  hinge_e: {type: revolute, node: e, release: [coupler]}
supports:
  a: pinned
  b: pinned
)";

// Oracle: Grübler's count for planar links, M = 3(n − 1) − 2j = 3·3 − 2·4 = 1 (four links with
// the ground, four pins), and the parallelogram's kinematics: the coupler translates without
// rotating, its two ends move alike, perpendicular to the crank, by the crank's rotation times its
// length; crank and rocker turn by the same angle.
TEST(FourBar, ParallelogramHasOneMechanismThatTranslatesTheCoupler) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(kFourBar));
  const ModalSolution modes = modal_analysis(fe, {.modes = 3});
  ASSERT_EQ(modes.rigid_modes, 1);
  const Eigen::VectorXd phi = modes.Z.col(0);
  const auto at = [&](const std::string& address) {
    return Eigen::VectorXd(fe.dofs.functional(address)).dot(phi);
  };
  const Eigen::Vector2d uc(at("c:ux"), at("c:uy")), ue(at("e:ux"), at("e:uy"));
  const double crank = at("a:rz");
  ASSERT_GT(std::abs(crank), 1e-3);
  EXPECT_LT((uc - ue).norm(), 1e-9 * uc.norm());
  EXPECT_LT(std::abs(uc.dot(Eigen::Vector2d(0.6, 0.8))), 1e-9 * uc.norm());
  EXPECT_NEAR(uc.norm(), 0.5 * std::abs(crank), 1e-9 * uc.norm());
  EXPECT_NEAR(at("b:rz"), crank, 1e-9 * std::abs(crank));
  EXPECT_LT(std::abs(at("coupler@0:rz")), 1e-9 * std::abs(crank));
  EXPECT_LT(std::abs(at("coupler@L:rz")), 1e-9 * std::abs(crank));
}

}  // namespace
}  // namespace quell
