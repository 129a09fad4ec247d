// 3D frame elements and the Timoshenko option against closed-form beam and shaft frequencies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quell/base/numbers.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/mode_classification.hpp"
#include "quell_test/structures.hpp"

namespace quell {
namespace frame3d_test {
namespace {

constexpr double kE = 2.0e11, kRho = 7850.0, kNu = 0.3, kG = kE / (2.0 * (1.0 + kNu));

Eigen::VectorXd frequencies_hz(const std::string& yaml, Eigen::Index modes) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(yaml));
  return modal_analysis(fe, {.modes = modes}).omega / two_pi;
}

// The FE frequency nearest to f.
double nearest(const Eigen::VectorXd& spectrum, double f) {
  return *std::min_element(spectrum.begin(), spectrum.end(),
                           [&](double a, double b) { return std::abs(a - f) < std::abs(b - f); });
}

// Clamped–free roots of cos x cosh x = −1 (Blevins, Formulas for Natural Frequency and Mode
// Shape, Table 8-1).
constexpr std::array kClampedFree{1.87510406871196, 4.69409113297418, 7.85475743823761};

// Oracle: Euler–Bernoulli cantilever frequencies with Iz (deflection along y, width b) and Iy
// (along z, height h), and the clamped–free shaft's torsion frequencies
// f = (2k−1)/(4L)·√(GJ/(ρ(Iy+Iz))), J from Roark Table 10.7 for the rectangle.
TEST(Frame3d, CantileverBendsInTwoPlanesAndTwists) {
  const double b = 0.01, h = 0.02, L = 1.0, A = b * h;
  const double Iy = b * h * h * h / 12.0, Iz = h * b * b * b / 12.0;
  const double J = h * b * b * b * (1.0 / 3.0 - 0.21 * (b / h) * (1.0 - std::pow(b / h, 4) / 12.0));
  const std::string yaml = R"(
dimension: 3d
materials: {steel: {E: 2.0e11, rho: 7850, nu: 0.3}}
sections: {bar: {shape: rectangle, width: 0.01, height: 0.02}}
nodes: {base: [0, 0, 0], tip: [1, 0, 0]}
links: {beam: {from: base, to: tip, material: steel, section: bar, elements: 100, up: [0, 0, 1]}}
supports: {base: fixed}
)";
  const Eigen::VectorXd f = frequencies_hz(yaml, 14);
  constexpr double kBending = 1e-6;  // Hermite bending, h⁴ convergence at 100 elements
  constexpr double kTorsion = 1e-4;  // linear torsion element, h² convergence
  for (double x : kClampedFree) {
    const double fy = x * x / (L * L) * std::sqrt(kE * Iz / (kRho * A)) / two_pi;
    const double fz = x * x / (L * L) * std::sqrt(kE * Iy / (kRho * A)) / two_pi;
    EXPECT_NEAR(nearest(f, fy) / fy, 1.0, kBending) << "y bending " << fy << " Hz";
    EXPECT_NEAR(nearest(f, fz) / fz, 1.0, kBending) << "z bending " << fz << " Hz";
  }
  const double ft = std::sqrt(kG * J / (kRho * (Iy + Iz))) / (4.0 * L);
  EXPECT_NEAR(nearest(f, ft) / ft, 1.0, kTorsion) << "torsion " << ft << " Hz";
}

// Oracle: the Timoshenko (1921) frequency equation of a simply supported beam, k = nπ/L:
// (ρ²I/κG)·ω⁴ − (ρA + ρIk²(1 + E/κG))·ω² + EIk⁴ = 0 (lower root), with Cowper's κ for the
// rectangle, 10(1+ν)/(12+11ν); and the Euler–Bernoulli option is stiffer.
TEST(Frame2d, TimoshenkoSimplySupportedBeam) {
  const double b = 0.05, h = 0.1, L = 1.0, A = b * h, I = b * h * h * h / 12.0;
  const double kappa = 10.0 * (1.0 + kNu) / (12.0 + 11.0 * kNu);
  const std::string yaml = R"(
materials: {steel: {E: 2.0e11, rho: 7850, nu: 0.3}}
sections: {bar: {shape: rectangle, width: 0.05, height: 0.1}}
nodes: {a: [0, 0], b: [1, 0]}
links: {beam: {from: a, to: b, material: steel, section: bar, elements: 100, theory: timoshenko}}
supports: {a: pinned, b: {free: [ux, rz]}}
)";
  const Eigen::VectorXd f = frequencies_hz(yaml, 6);
  // The Timoshenko element converges as h² when shear dominates it (Φ ≈ 300 at 100 elements):
  // 1.4e-5 and 6.3e-5 on modes 2 and 3, a quarter of that at 200 elements.
  constexpr double kTolerance = 1e-4;
  for (int n = 1; n <= 3; ++n) {
    const double k = n * std::numbers::pi / L;
    const double a4 = kRho * kRho * I / (kappa * kG);
    const double a2 = kRho * A + kRho * I * k * k * (1.0 + kE / (kappa * kG));
    const double a0 = kE * I * k * k * k * k;
    const double w2 = (a2 - std::sqrt(a2 * a2 - 4.0 * a4 * a0)) / (2.0 * a4);
    const double exact = std::sqrt(w2) / two_pi;
    EXPECT_NEAR(nearest(f, exact) / exact, 1.0, kTolerance) << "mode " << n;
    const double euler_bernoulli = k * k * std::sqrt(kE * I / (kRho * A)) / two_pi;
    EXPECT_GT(euler_bernoulli, 1.01 * exact);
  }
}

// Oracle: a second assembly — the 2L2JM built in space (hinge axis z, joint 1 free only about
// z) has the plane model's in-plane frequencies among its own, and the same two mechanisms.
TEST(Frame3d, PlaneTwoLinkEmbeddedInSpace) {
  const std::string space = R"(
dimension: 3d
mechanisms: 2
materials: {steel: {E: 2.0e11, rho: 7850}}
sections: {bar: {shape: rectangle, width: 0.01, height: 0.01}}
nodes: {joint1: [0, 0, 0], joint2: [1, 0, 0], tip: [2, 0, 0]}
links:
  link1: {from: joint1, to: joint2, material: steel, section: bar, elements: 20}
  link2: {from: joint2, to: tip, material: steel, section: bar, elements: 20}
joints: {joint2: {type: revolute, node: joint2, axis: [0, 0, 1]}}
supports: {joint1: {free: [rz]}}
)";
  const fem::FeModel fe = fem::assemble(fem::parse_structure(space));
  const ModalSolution s = modal_analysis(fe, {.modes = 30});
  EXPECT_EQ(s.rigid_modes, 2);
  const Eigen::VectorXd f3 = s.omega / two_pi;
  const Eigen::VectorXd f2 = frequencies_hz(testing::two_link_yaml(20), 8);
  for (Eigen::Index k = 2; k < 8; ++k)
    EXPECT_NEAR(nearest(f3, f2[k]) / f2[k], 1.0, 1e-10) << "mode " << k + 1;
}

// Oracle: the closed-form mode families of a clamped 3D cantilever along x with the section's
// height along z — the softest bending deflects along y (lateral), the next along z (vertical),
// the first torsion and axial modes are pure; kinetic-energy fractions of a pure mode are 1.
TEST(ModeClassification, CantileverFamilies) {
  const std::string yaml = R"(
dimension: 3d
materials: {steel: {E: 2.0e11, rho: 7850, nu: 0.3}}
sections: {bar: {shape: rectangle, width: 0.01, height: 0.02}}
nodes: {base: [0, 0, 0], tip: [1, 0, 0]}
links: {beam: {from: base, to: tip, material: steel, section: bar, elements: 20}}
supports: {base: fixed}
)";
  const fem::FeModel fe = fem::assemble(fem::parse_structure(yaml));
  const ModalSolution s = modal_analysis(fe, {.modes = 14});
  const std::vector<ModeClass> c = classify_modes(fe, s);
  EXPECT_EQ(c[0].kind, ModeKind::lateral);
  EXPECT_EQ(c[1].kind, ModeKind::vertical);
  EXPECT_NEAR(c[0].energy.lateral, 1.0, 1e-12);
  EXPECT_NEAR(c[1].energy.vertical, 1.0, 1e-12);
  int torsional = 0, axial = 0;
  for (const ModeClass& m : c) {
    torsional += m.kind == ModeKind::torsional;
    axial += m.kind == ModeKind::axial;
    const double sum = m.energy.vertical + m.energy.lateral + m.energy.axial + m.energy.torsional;
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  // Below 14 modes: torsion at 1.52 kHz and 4.55 kHz, axial at 1.26 kHz (c/4L).
  EXPECT_GE(torsional, 1);
  EXPECT_EQ(axial, 1);
  EXPECT_EQ(mode_kind_name(c[1].kind), "vertical");
}

}  // namespace
}  // namespace frame3d_test
}  // namespace quell
