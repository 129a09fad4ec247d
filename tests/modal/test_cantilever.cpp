// The cantilever of thesis Table 3.1 (1 m, 10×10 mm, steel), plane Hermite frame elements.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "quell/base/numbers.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/convergence.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell_test/structures.hpp"

namespace quell {
namespace {

using testing::cantilever_yaml;

Eigen::VectorXd frequencies_hz(const std::string& yaml, ModalOptions options = {}) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(yaml));
  return modal_analysis(fe, options).omega / two_pi;
}

// The first `count` roots of cos x·cosh x = −1 (clamped–free Euler–Bernoulli beam), by
// bisection of cos x + 1/cosh x on brackets around (k − ½)π.
std::vector<double> clamped_free_roots(int count) {
  std::vector<double> roots;
  for (int k = 1; k <= count; ++k) {
    double a = (k - 0.5) * std::numbers::pi - 0.5, b = a + 1.0;
    auto g = [](double x) { return std::cos(x) + 1.0 / std::cosh(x); };
    for (int it = 0; it < 200; ++it) {
      const double m = 0.5 * (a + b);
      (g(a) * g(m) <= 0.0 ? b : a) = m;
    }
    roots.push_back(0.5 * (a + b));
  }
  return roots;
}

// Oracle: the exact Euler–Bernoulli frequencies ω = (βL)²/L²·√(EI/ρA).
std::vector<double> exact_hz(int count) {
  using namespace testing;
  std::vector<double> f;
  for (double x : clamped_free_roots(count))
    f.push_back(x * x / (kLength * kLength) * std::sqrt(kE * kInertia / (kRho * kArea)) / two_pi);
  return f;
}

// The thesis prints frequencies truncated (not rounded) to 4 significant digits.
double truncate4(double f) {
  const double unit = std::pow(10.0, std::floor(std::log10(f)) - 3.0);
  return std::floor(f / unit + 1e-9) * unit;
}

// Oracle: thesis Table 3.2, manual-FEM columns. The table's four manual columns are 3, 4, 6 and
// 9 elements (its change index 75.29% = (1223 − 697.7)/697.7 is relative to the 9-element
// column; the text gives 703.7 Hz for 6 elements). The thesis computed with I = 8.33e-10 m⁴
// (bh³/12 rounded to 3 digits): with it every one of the 24 printed values is our value
// truncated to 4 digits; with the exact I they are 0.02% higher.
TEST(Cantilever, ReproducesThesisTable32ManualFem) {
  const std::map<int, std::vector<double>> table{{3, {8.153, 51.25, 144.8, 326.1, 613.8, 1223.}},
                                                 {4, {8.152, 51.14, 144.1, 284.3, 528.9, 849.5}},
                                                 {6, {8.152, 51.10, 143.3, 282.1, 470.3, 703.7}},
                                                 {9, {8.152, 51.09, 143.1, 280.7, 465.1, 697.7}}};
  for (const auto& [elements, printed] : table) {
    // The lowest six modes are the bending modes (the first axial one is at ≈ 1262 Hz).
    const Eigen::VectorXd f = frequencies_hz(cantilever_yaml(elements, "{A: 1.0e-4, I: 8.33e-10}"));
    for (std::size_t k = 0; k < printed.size(); ++k)
      EXPECT_NEAR(truncate4(f[Eigen::Index(k)]), printed[k], 1e-9 * printed[k])
          << elements << " elements, mode " << k + 1 << ": " << f[Eigen::Index(k)] << " Hz";
  }
}

// Oracle: the characteristic equation cos βL cosh βL = −1, solved above.
TEST(Cantilever, ConvergesToExactEulerBernoulli) {
  // Hermite elements converge as h⁴; at 100 elements mode 6 is within 2e-7.
  constexpr double kTolerance = 1e-6;
  const Eigen::VectorXd f = frequencies_hz(cantilever_yaml(100));
  const std::vector<double> exact = exact_hz(6);
  for (std::size_t k = 0; k < exact.size(); ++k)
    EXPECT_NEAR(f[Eigen::Index(k)] / exact[k], 1.0, kTolerance) << "mode " << k + 1;
}

// Oracle: for an Euler–Bernoulli cantilever every mass-normalized mode has |φ(L)| = 2/√(ρAL)
// (∫φ² = L·φ(L)²/4 for the clamped–free eigenfunctions).
TEST(Cantilever, MassNormalizedTipDisplacement) {
  using namespace testing;
  // The mode shapes converge as h⁴ too; at 100 elements mode 6 is within 1.3e-6.
  constexpr double kTolerance = 5e-6;
  const fem::FeModel fe = fem::assemble(fem::parse_structure(cantilever_yaml(100)));
  const ModalSolution s = modal_analysis(fe, {.modes = 6});
  const ModalModel m = modal_model(s, fe.dofs, {"tip:uy"});
  const double expected = 2.0 / std::sqrt(kRho * kArea * kLength);
  for (Eigen::Index k = 0; k < 6; ++k)
    EXPECT_NEAR(std::abs(m.row("tip:uy")[k]) / expected, 1.0, kTolerance) << "mode " << k + 1;
  EXPECT_LE(s.orthonormality_error, 1e-12);
}

// Oracle: a second method — the sparse shift-invert solver agrees with the dense one. Both are
// backward stable on the assembled pencil, so a frequency is accurate to about ε·λmax/λ, which
// grows as n⁴ (λmax/λ1 ≈ 3e9 at 100 elements): 1e-7 (observed 3e-8; at 400 elements the dense
// solver's mode 1 is off by 7e-6, the sparse one's by 2e-6).
constexpr double kSolversAgree = 1e-7;
TEST(Cantilever, SparseSolverAgreesWithDense) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(cantilever_yaml(100)));
  const ModalSolution dense = modal_analysis(fe, {.modes = 10, .method = EigenMethod::dense});
  const ModalSolution sparse = modal_analysis(fe, {.modes = 10, .method = EigenMethod::sparse});
  ASSERT_TRUE(sparse.converged);
  for (Eigen::Index k = 0; k < 10; ++k) {
    EXPECT_NEAR(sparse.omega[k] / dense.omega[k], 1.0, kSolversAgree) << "mode " << k + 1;
    // Mode shapes agree up to sign: |z_sᵀ M z_d| = 1.
    EXPECT_NEAR(std::abs(sparse.Z.col(k).dot(fe.M * dense.Z.col(k))), 1.0, kSolversAgree);
  }
}

// Oracle: the exact frequencies; the shipped example's mesh is converged to 1e-4.
TEST(Cantilever, ShippedExampleIsConverged) {
  const char* root = std::getenv("QUELL_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const fem::FeModel fe =
      fem::assemble(fem::read_structure(std::string(root) + "/examples/cantilever/structure.yaml"));
  const ModalSolution s = modal_analysis(fe, {});
  const std::vector<double> exact = exact_hz(6);
  for (std::size_t k = 0; k < exact.size(); ++k)
    EXPECT_NEAR(s.omega[Eigen::Index(k)] / two_pi / exact[k], 1.0, 1e-4) << "mode " << k + 1;
  const ModalModel m = modal_model(s, fe.dofs, {"tip:uy", "actuator:rz"});
  EXPECT_EQ(m.rigid_modes(), 0);
}

// Oracle: thesis Table 3.2, "% Change" row of the manual FEM (6th mode against 9 elements):
// 75.29, 21.75, 0.860, which the thesis computed from its printed frequencies; from those
// (our frequencies truncated as printed) the index agrees to 0.01 percentage points (the last
// printed digit; the thesis rounds some and truncates others).
TEST(Cantilever, ConvergenceStudyChangeIndex) {
  const fem::Structure s =
      fem::parse_structure(testing::cantilever_yaml(1, "{A: 1.0e-4, I: 8.33e-10}"));
  const ConvergenceStudy study = convergence_study(s, {3, 4, 6, 9}, 6);
  const std::vector<double> printed{75.29, 21.75, 0.860};
  const Eigen::VectorXd f6 = study.frequencies_hz.row(5);
  for (std::size_t c = 0; c < printed.size(); ++c) {
    const Eigen::Index i = Eigen::Index(c);
    const double from_printed = 100.0 * (truncate4(f6[i]) - truncate4(f6[3])) / truncate4(f6[3]);
    EXPECT_NEAR(from_printed, printed[c], 0.01) << "column " << c;
    EXPECT_NEAR(study.change_index(5, i), std::abs(f6[i] - f6[3]) / f6[3], 1e-15);
  }
  EXPECT_EQ(study.change_index(5, 3), 0.0);
  const std::string table = format_convergence_table(study);
  EXPECT_NE(table.find("% change"), std::string::npos);
  EXPECT_NE(table.find("697.7"), std::string::npos);
}

}  // namespace
}  // namespace quell
