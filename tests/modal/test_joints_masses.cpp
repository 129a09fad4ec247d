// Springs, stiff hinges, lumped masses and lumped element mass against closed-form beams.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "quell/base/numbers.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell_test/structures.hpp"

namespace quell {
namespace {

// The first `count` positive roots of g, by a scan in steps of 0.01 and bisection.
std::vector<double> roots(const std::function<double(double)>& g, int count) {
  std::vector<double> out;
  for (double x = 0.5; int(out.size()) < count; x += 0.01) {
    double a = x, b = x + 0.01;
    if (g(a) * g(b) > 0.0) continue;
    for (int it = 0; it < 100; ++it) {
      const double m = 0.5 * (a + b);
      (g(a) * g(m) <= 0.0 ? b : a) = m;
    }
    out.push_back(0.5 * (a + b));
  }
  return out;
}

// Frequency [Hz] of a Table 3.1 beam of length `length` for the root x = βL.
double beam_hz(double x, double length) {
  using namespace testing;
  return x * x / (length * length) * std::sqrt(kE * kInertia / (kRho * kArea)) / two_pi;
}

// Oracle: a hinge with a very stiff spring (k = 1e8 N·m/rad, 6e5 × EI/L) makes the 2L2JM a
// pinned–free beam of length 2 m: one rigid mode, then the roots of tan x = tanh x (Blevins,
// Formulas for Natural Frequency and Mode Shape, Table 8-1), to about EI/(kL) ≈ 2e-6. Not
// stiffer: the dense solver's error in the first flexible mode grows with k (k = 1e9: ±2e-5,
// different on two machines of this workplace; 1e11: 1 %), rounding, not physics.
TEST(Joints, StiffHingeSpringGivesPinnedFreeBeam) {
  std::string yaml = testing::two_link_yaml(50);
  yaml.replace(yaml.find("mechanisms: 2"), 13, "mechanisms: 1");
  yaml.replace(yaml.find("node: joint2}"), 13, "node: joint2, stiffness: 1.0e8}");
  const ModalSolution s = modal_analysis(fem::assemble(fem::parse_structure(yaml)), {.modes = 6});
  EXPECT_EQ(s.rigid_modes, 1);
  EXPECT_EQ(s.omega[0], 0.0);
  const std::vector<double> x = roots([](double v) { return std::tan(v) - std::tanh(v); }, 20);
  // tan has poles: keep the roots where tan x − tanh x changes sign through zero, not a pole.
  std::vector<double> zeros;
  for (double r : x)
    if (std::abs(std::tan(r) - std::tanh(r)) < 1e-6) zeros.push_back(r);
  ASSERT_GE(zeros.size(), 5u);
  for (Eigen::Index k = 1; k < 6; ++k) {
    const double exact = beam_hz(zeros[std::size_t(k - 1)], 2.0);
    EXPECT_NEAR(s.omega[k] / two_pi / exact, 1.0, 1e-5) << "mode " << k + 1;
  }
}

// Oracle: a cantilever with a tip mass m, μ = m/(ρAL): 1 + cos x cosh x + μx(cos x sinh x −
// sin x cosh x) = 0 (Blevins, Table 8-1 footnote; Laura et al. 1974).
TEST(LumpedMass, CantileverWithTipMass) {
  using namespace testing;
  const double mu = 0.5, m = mu * kRho * kArea * kLength;
  const std::string yaml =
      cantilever_yaml(100) + fmt::format("masses: [{{at: tip, mass: {}}}]\n", m);
  const ModalSolution s = modal_analysis(fem::assemble(fem::parse_structure(yaml)), {.modes = 4});
  const std::vector<double> x = roots(
      [&](double v) {
        return (1.0 + std::cos(v) * std::cosh(v) +
                mu * v * (std::cos(v) * std::sinh(v) - std::sin(v) * std::cosh(v))) /
               std::cosh(v);
      },
      4);
  for (Eigen::Index k = 0; k < 4; ++k)
    EXPECT_NEAR(s.omega[k] / two_pi / beam_hz(x[std::size_t(k)], kLength), 1.0, 1e-6)
        << "mode " << k + 1;
}

// Oracle: the exact cantilever frequencies; HRZ-lumped elements converge (as h², from below)
// to them — within 2e-4 at 200 elements on the first four modes.
TEST(LumpedMass, LumpedElementsConverge) {
  std::string yaml = testing::cantilever_yaml(200);
  yaml.insert(yaml.find("elements"), "mass: lumped, ");
  const ModalSolution s = modal_analysis(fem::assemble(fem::parse_structure(yaml)), {.modes = 4});
  const std::vector<double> x = roots([](double v) { return std::cos(v) + 1.0 / std::cosh(v); }, 4);
  for (Eigen::Index k = 0; k < 4; ++k) {
    const double exact = beam_hz(x[std::size_t(k)], testing::kLength);
    EXPECT_NEAR(s.omega[k] / two_pi / exact, 1.0, 2e-4) << "mode " << k + 1;
    EXPECT_LT(s.omega[k] / two_pi, exact) << "mode " << k + 1;
  }
}

// Oracle: the kinematics of a guided base (free only in vertical translation, as the thesis's
// 5-DOF analysis) — a cantilever on it has exactly one rigid mode, a vertical translation in
// which every point moves by the same amount.
TEST(Supports, GuidedBaseHasOneTranslationMode) {
  std::string yaml = testing::cantilever_yaml(10);
  yaml.replace(yaml.find("base: fixed"), 11, "base: {free: [uy]}");
  yaml = "mechanisms: 1\n" + yaml;
  const fem::FeModel fe = fem::assemble(fem::parse_structure(yaml));
  const ModalSolution s = modal_analysis(fe, {.modes = 3});
  ASSERT_EQ(s.rigid_modes, 1);
  const double tip = fe.dofs.functional("tip:uy").dot(s.Z.col(0));
  const double base = fe.dofs.functional("base:uy").dot(s.Z.col(0));
  EXPECT_NEAR(tip / base, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(base), 1.0 / std::sqrt(testing::kRho * testing::kArea), 1e-12);
}

}  // namespace
}  // namespace quell
