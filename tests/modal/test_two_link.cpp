// The two-link two-joint manipulator (2L2JM) of thesis section 3.2: two links of Table 3.1,
// pinned at joint 1, free hinge at joint 2 (nodal assembly with a double node at the hinge).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/base/numbers.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell_test/structures.hpp"

namespace quell {
namespace {

using testing::two_link_yaml;

// Frequency-equation determinant of the pinned–hinge–free Euler–Bernoulli beam pair, each link
// w = a₁cosh βx + a₂sinh βx + a₃cos βx + a₄sin βx, at x = βL: pin (w = w'' = 0), hinge (w
// continuous, w'' = 0 on both sides, w''' continuous), free end (w'' = w''' = 0).
double hinge_determinant(double x) {
  const double ch = std::cosh(x), sh = std::sinh(x), c = std::cos(x), s = std::sin(x);
  Eigen::Matrix<double, 8, 8> D = Eigen::Matrix<double, 8, 8>::Zero();
  D.row(0) << 1, 0, 1, 0, 0, 0, 0, 0;
  D.row(1) << 1, 0, -1, 0, 0, 0, 0, 0;
  D.row(2) << ch, sh, c, s, -1, 0, -1, 0;
  D.row(3) << ch, sh, -c, -s, 0, 0, 0, 0;
  D.row(4) << 0, 0, 0, 0, 1, 0, -1, 0;
  D.row(5) << sh, ch, s, -c, 0, -1, 0, 1;
  D.row(6) << 0, 0, 0, 0, ch, sh, -c, -s;
  D.row(7) << 0, 0, 0, 0, sh, ch, s, -c;
  return D.determinant();
}

// Oracle: the exact flexible frequencies [Hz] from the roots of hinge_determinant (scan for sign
// changes, then bisection).
std::vector<double> exact_flexible_hz(int count) {
  using namespace testing;
  std::vector<double> f;
  const double scale = std::sqrt(kE * kInertia / (kRho * kArea)) / (kLength * kLength) / two_pi;
  for (double x = 0.3; int(f.size()) < count; x += 0.01) {
    double a = x, b = x + 0.01;
    if (hinge_determinant(a) * hinge_determinant(b) > 0.0) continue;
    for (int it = 0; it < 100; ++it) {
      const double m = 0.5 * (a + b);
      (hinge_determinant(a) * hinge_determinant(m) <= 0.0 ? b : a) = m;
    }
    const double root = 0.5 * (a + b);
    f.push_back(root * root * scale);
  }
  return f;
}

ModalSolution solve(const std::string& yaml, ModalOptions options = {}) {
  return modal_analysis(fem::assemble(fem::parse_structure(yaml)), options);
}

// Oracle: the mechanism (a pin and a free hinge) has exactly two rigid-body modes; they are
// reported with ω = 0 exactly and an M-orthonormal basis that K annihilates.
TEST(TwoLink, TwoRigidModesExactlyZero) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(two_link_yaml(10)));
  ASSERT_EQ(fe.rigid_modes.cols(), 2);
  const ModalSolution s = modal_analysis(fe, {});
  EXPECT_EQ(s.rigid_modes, 2);
  EXPECT_EQ(s.omega[0], 0.0);
  EXPECT_EQ(s.omega[1], 0.0);
  EXPECT_GT(s.omega[2], 2.0 * std::numbers::pi * 20.0);
  const Eigen::MatrixXd R = s.Z.leftCols(2);
  EXPECT_LE((fe.K * R).norm(), 1e-9 * fe.K.norm() * R.norm());
  EXPECT_LE(s.orthonormality_error, 1e-12);
}

// Oracle: the transfer-determinant frequencies of the exact Euler–Bernoulli problem.
TEST(TwoLink, ConvergesToExactEulerBernoulli) {
  constexpr double kTolerance = 1e-5;  // h⁴ convergence: 100 elements per link
  const ModalSolution s = solve(two_link_yaml(100));
  const std::vector<double> exact = exact_flexible_hz(6);
  for (std::size_t k = 0; k < exact.size(); ++k)
    EXPECT_NEAR(s.omega[Eigen::Index(k) + 2] / two_pi / exact[k], 1.0, kTolerance)
        << "flexible mode " << k + 1;
}

// Oracle: thesis Table 3.3, FEA-A (ANSYS BEAM188, 100 elements/link) column; BEAM188 is a
// Timoshenko element, so the Euler–Bernoulli values sit slightly above it (≤ 0.3%) and the
// Timoshenko option is closer on every mode.
TEST(TwoLink, AgreesWithThesisAnsysColumn) {
  const std::vector<double> ansys{26.69, 46.18, 99.28, 133.5, 217.2, 266.7};
  const ModalSolution eb = solve(two_link_yaml(100));
  std::string timoshenko = two_link_yaml(100);
  for (std::size_t at = timoshenko.find("elements"); at != std::string::npos;
       at = timoshenko.find("elements", at + 40))
    timoshenko.insert(at, "theory: timoshenko, ");
  const ModalSolution ti = solve(timoshenko);
  for (std::size_t k = 0; k < ansys.size(); ++k) {
    const double f_eb = eb.omega[Eigen::Index(k) + 2] / two_pi;
    const double f_ti = ti.omega[Eigen::Index(k) + 2] / two_pi;
    EXPECT_NEAR(f_eb / ansys[k], 1.0, 3e-3) << "mode " << k + 3;
    EXPECT_LT(std::abs(f_ti - ansys[k]), std::abs(f_eb - ansys[k])) << "mode " << k + 3;
  }
}

// Oracle: a second method — sparse shift-invert (negative shift) finds the same two rigid modes
// and flexible frequencies as the dense solver, to ε·λmax/λ (see the cantilever's test).
TEST(TwoLink, SparseSolverFindsRigidAndFlexibleModes) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(two_link_yaml(100)));
  const ModalSolution dense = modal_analysis(fe, {.modes = 8, .method = EigenMethod::dense});
  const ModalSolution sparse = modal_analysis(fe, {.modes = 8, .method = EigenMethod::sparse});
  ASSERT_TRUE(sparse.converged);
  EXPECT_EQ(sparse.rigid_modes, 2);
  EXPECT_EQ(sparse.omega[0], 0.0);
  EXPECT_EQ(sparse.omega[1], 0.0);
  for (Eigen::Index k = 2; k < 8; ++k)
    EXPECT_NEAR(sparse.omega[k] / dense.omega[k], 1.0, 1e-7) << "mode " << k + 1;
}

// Oracle: without the structure's rigid basis, the two zero eigenvalues are still identified
// (numerically) as rigid modes.
TEST(TwoLink, RigidModesIdentifiedNumerically) {
  const fem::FeModel fe = fem::assemble(fem::parse_structure(two_link_yaml(20)));
  const ModalSolution s = modal_analysis(fe.K, fe.M, Eigen::MatrixXd(), {});
  EXPECT_EQ(s.rigid_modes, 2);
  EXPECT_EQ(s.omega[1], 0.0);
  EXPECT_GT(s.omega[2], 0.0);
}

// Oracle: the exact frequencies; the shipped example's mesh is converged to 1e-4.
TEST(TwoLink, ShippedExampleIsConverged) {
  const char* root = std::getenv("QUELL_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const fem::FeModel fe =
      fem::assemble(fem::read_structure(std::string(root) + "/examples/two_link/structure.yaml"));
  const ModalSolution s = modal_analysis(fe, {});
  ASSERT_EQ(s.rigid_modes, 2);
  const std::vector<double> exact = exact_flexible_hz(6);
  for (std::size_t k = 0; k < exact.size(); ++k)
    EXPECT_NEAR(s.omega[Eigen::Index(k) + 2] / two_pi / exact[k], 1.0, 1e-4) << "mode " << k + 3;
  const ModalModel m =
      modal_model(s, fe.dofs, {"tip:uy", "joint1:rz", "disturbance:uy", "link2@0:rz"});
  EXPECT_EQ(m.rigid_modes(), 2);
}

}  // namespace
}  // namespace quell
