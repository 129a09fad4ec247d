// Mode kinds by part (quell/modal/mode_classification.hpp): a mode with more than half of its
// kinetic energy in one part's links is of that part's kind, as thesis Table 2.2 calls the
// bending of the 5-DOF arm's ball screw a "ball screw" mode whatever its plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/mode_classification.hpp"

namespace quell {
namespace {

// A slender steel rod (5 mm, 0.5 m) on the tip of a stubby steel post (200 mm square, 0.5 m):
// the post's first bending (~650 Hz) is ~50 times the rod's (~14 Hz).
std::string rod_on_post(const std::string& part) {
  return R"(
dimension: 3d
materials: {steel: {E: 2.0e11, rho: 7850, nu: 0.3}}
sections:
  post: {shape: rectangle, width: 0.2, height: 0.2}
  rod: {shape: circle, diameter: 0.005}
nodes: {base: [0, 0, 0], top: [0, 0, 0.5], tip: [0.5, 0, 0.5]}
links:
  post: {from: base, to: top, material: steel, section: post, elements: 8, up: [1, 0, 0]}
  rod: {from: top, to: tip, material: steel, section: rod, elements: 20)" +
         part + R"(}
supports: {base: fixed}
)";
}

// Oracle: the rod's first modes are the clamped rod's (Blevins Table 8-1, λ₁ = 1.8751: f =
// λ₁²/(2πL²)·√(EI/ρA), the post's compliance ~1e-4 of it) with ≥ 99 % of their kinetic energy in
// the rod; the post's own bending mode has almost none there.
TEST(ModeClassification, ModesOfAPartAreOfItsKind) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(rod_on_post(", part: ball_screw")));
  const ModalSolution s = modal_analysis(fe, {.modes = 12});
  const std::vector<ModeClass> c = classify_modes(fe, s);
  const double d = 0.005, L = 0.5;
  const double rod = std::pow(1.87510406871196, 2) / (2 * std::numbers::pi * L * L) *
                     std::sqrt(2.0e11 * d * d / 16 / 7850);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(s.omega(k) / (2 * std::numbers::pi) / rod, 1.0, 1e-3) << k;
    EXPECT_EQ(c[std::size_t(k)].kind, ModeKind::part) << k;
    EXPECT_EQ(mode_kind_name(c[std::size_t(k)]), "ball_screw") << k;
    EXPECT_GT(c[std::size_t(k)].part_share, 0.99) << k;
  }
  int post_modes = 0;
  for (const ModeClass& m : c)
    if (m.part_share < 0.01) {
      ++post_modes;
      EXPECT_NE(m.kind, ModeKind::part);
      EXPECT_EQ(m.part, "ball_screw");
    }
  EXPECT_GE(post_modes, 1);  // the post's first bending, near 650 Hz
  // Without parts, the rule of the families: the rod's two bending planes (one frequency, so
  // any two orthogonal planes), lateral or vertical.
  const fem::FeModel plain = fem::assemble(fem::parse_structure(rod_on_post("")));
  const std::vector<ModeClass> p = classify_modes(plain, modal_analysis(plain, {.modes = 2}));
  for (const ModeClass& m : p) {
    EXPECT_TRUE(m.kind == ModeKind::lateral || m.kind == ModeKind::vertical);
    EXPECT_EQ(m.part, "");
    EXPECT_EQ(m.part_share, 0.0);
  }
}

// Oracle: the families of a clamped cantilever along x are pure (tests/modal/test_frame3d.cpp), so
// with lateral_axis y its deflection along y is lateral and everything in the x–z plane — the
// deflection along z and the axial mode along x — is vertical, as thesis Table 2.2 calls an arm's
// in-plane modes.
TEST(ModeClassification, KindsByThePlaneOfMotion) {
  const std::string yaml = R"(
dimension: 3d
lateral_axis: [0, 1, 0]
materials: {steel: {E: 2.0e11, rho: 7850, nu: 0.3}}
sections: {bar: {shape: rectangle, width: 0.01, height: 0.02}}
nodes: {base: [0, 0, 0], tip: [1, 0, 0]}
links: {beam: {from: base, to: tip, material: steel, section: bar, elements: 20}}
supports: {base: fixed}
)";
  const fem::FeModel fe = fem::assemble(fem::parse_structure(yaml));
  const ModalSolution s = modal_analysis(fe, {.modes = 14});
  const std::vector<ModeClass> c = classify_modes(fe, s);
  int axial = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    ASSERT_TRUE(c[k].kind == ModeKind::lateral || c[k].kind == ModeKind::vertical) << k;
    if (c[k].energy.lateral > 0.999) {
      EXPECT_EQ(c[k].kind, ModeKind::lateral) << k;
    }
    if (c[k].energy.vertical > 0.999) {
      EXPECT_EQ(c[k].kind, ModeKind::vertical) << k;
    }
    if (c[k].energy.axial > 0.999) {
      EXPECT_EQ(c[k].kind, ModeKind::vertical) << k;
      ++axial;
    }
  }
  EXPECT_EQ(c[0].kind, ModeKind::lateral);  // the softest bending, along y (width 0.01)
  EXPECT_EQ(c[1].kind, ModeKind::vertical);
  EXPECT_EQ(axial, 1);  // at 1.26 kHz (c/4L), below the 14th mode
}

}  // namespace
}  // namespace quell
