// Tests of care's closed loop in the Hamiltonian's Schur basis (closed_loop_schur.hpp): the
// eigenvalues read from a quasi-triangular form against DGEEV, the Newton correction solved in
// the Schur basis against lyap (SB03MD, a second method) and its own Lyapunov residual, the
// ordered Schur block of the blocked reordering (its invariance residual), and the closed-loop
// poles care now reports against the eigenvalues of A − BK recomputed here.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>

#include "linalg/closed_loop_schur.hpp"
#include "linalg/real_schur.hpp"
#include "linalg/stable_invariant_subspace.hpp"
#include "linalg/tolerances.hpp"
#include "quell/linalg/eigenvalues.hpp"
#include "quell/linalg/lyap.hpp"
#include "quell/linalg/riccati.hpp"
#include "test_systems.hpp"

namespace quell {
namespace {

using testing::kSecondMethodTolerance;

// Orthogonal transformations of a 60×60 matrix of Frobenius norm ~60: a few hundred rounding
// errors relative to it.
constexpr double kBackwardStable = 1e-12;
// The eigenvalues of two backward-stable computations (DGEES here, DGEEV there) of a random
// matrix: each off by ε‖M‖ times the eigenvalue's condition (up to ~1e3 for seeded random
// matrices of this size).
constexpr double kEigenvalueAgreement = 1e-10;

// The largest distance from a value of `a` to the nearest value of `b`, relative to max |b|.
double nearest_distance(const ComplexVector& a, const ComplexVector& b) {
  double worst = 0.0;
  for (const Complex& x : a) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Complex& y : b) nearest = std::min(nearest, std::abs(x - y));
    worst = std::max(worst, nearest);
  }
  return worst / b.cwiseAbs().maxCoeff();
}

// A stable quasi-triangular T (the real Schur form of a seeded random matrix shifted left).
Matrix stable_schur_form(Eigen::Index n, unsigned seed) {
  Matrix M = testing::random_matrix(n, n, seed);
  M.diagonal().array() -= 2.0 * M.norm();
  return linalg_detail::real_schur("test", "M", M).T;
}

// Oracle: DGEEV of the matrix whose real Schur form T is (a second method).
TEST(ClosedLoopSchur, EigenvaluesOfTheQuasiTriangularFormAreDgeevs) {
  const Matrix M = testing::random_matrix(60, 60, 5u);
  const Matrix T = linalg_detail::real_schur("test", "M", M).T;
  const ComplexVector lambda = linalg_detail::quasi_triangular_eigenvalues(T);
  ASSERT_EQ(lambda.size(), 60);
  EXPECT_LT(nearest_distance(lambda, eigenvalues(M, "test", "M")), kEigenvalueAgreement);
  EXPECT_GT(lambda.imag().cwiseAbs().maxCoeff(), 0.0);  // complex pairs were read
}

// Oracle: lyap (SB03MD: its own Schur form of F) on F = V T V⁻¹, and the residual
// FᵀΔ + ΔF + R recomputed here.
TEST(ClosedLoopSchur, NewtonCorrectionEqualsLyapOfTheClosedLoop) {
  const Eigen::Index n = 60;
  const Matrix T = stable_schur_form(n, 11u);
  const Matrix V = Matrix::Identity(n, n) + 0.1 * testing::random_matrix(n, n, 12u);
  const Matrix F = V * T * V.inverse();
  const Matrix G = testing::random_matrix(n, n, 13u);
  const Matrix residual = G + G.transpose();
  const auto delta = linalg_detail::newton_correction_in_schur_basis(V, T, residual);
  ASSERT_TRUE(delta.has_value());
  const Matrix expected = lyap(F.transpose(), residual).X;
  EXPECT_LT((*delta - expected).norm(), kSecondMethodTolerance * expected.norm());
  const Matrix lyapunov = F.transpose() * *delta + *delta * F + residual;
  EXPECT_LT(lyapunov.norm(), kSecondMethodTolerance * residual.norm());
}

// Oracle: the contract: a basis with reciprocal condition below 1e-8 is declined (nullopt).
TEST(ClosedLoopSchur, IllConditionedBasisIsDeclined) {
  const Eigen::Index n = 4;
  const Matrix T = stable_schur_form(n, 21u);
  Vector scales = Vector::Ones(n);
  scales(3) = 1e-12;
  EXPECT_FALSE(linalg_detail::newton_correction_in_schur_basis(Matrix(scales.asDiagonal()), T,
                                                               Matrix::Identity(n, n))
                   .has_value());
}

// Oracle: invariance M U = U T₁₁ and the eigenvalues of T₁₁ = the stable ones of M (DGEEV).
TEST(ClosedLoopSchur, OrderedSchurBlockSpansTheStableSubspace) {
  const Matrix M = testing::random_matrix(60, 60, 31u);
  linalg_detail::RealSchur schur = linalg_detail::real_schur("test", "M", M);
  const linalg_detail::OrderedStableSchur ordered =
      linalg_detail::ordered_stable_schur("test", std::move(schur.T), std::move(schur.Z));
  ASSERT_EQ(ordered.T11.rows(), ordered.U.cols());
  EXPECT_LT((M * ordered.U - ordered.U * ordered.T11).norm(), kBackwardStable * M.norm());
  ComplexVector all = eigenvalues(M, "test", "M");
  std::vector<Complex> stable;
  for (const Complex& z : all)
    if (z.real() < 0.0) stable.push_back(z);
  const ComplexVector lambda = linalg_detail::quasi_triangular_eigenvalues(ordered.T11);
  ASSERT_EQ(lambda.size(), static_cast<Eigen::Index>(stable.size()));
  EXPECT_LT(nearest_distance(lambda, Eigen::Map<const ComplexVector>(
                                         stable.data(), static_cast<Eigen::Index>(stable.size()))),
            kEigenvalueAgreement);
}

// Oracle: DGEEV of A − BK with care's K, recomputed here. On the thesis cantilever (ζ = 5e-5,
// ω to 5.19e4 rad/s: the Newton path) care reports the Hamiltonian's stable eigenvalues; they
// are the poles of its refined closed loop to kRefinedPoles.
TEST(ClosedLoopSchur, CarePolesAreThoseOfTheRefinedClosedLoop) {
  constexpr double kRefinedPoles = 1e-9;  // relative to max |pole|: eigenvalue conditioning
  const testing::ModalModel model = testing::thesis_cantilever();
  const Eigen::Index n = model.A.rows();
  const Matrix Q = 1e6 * model.C.transpose() * model.C + 1e-6 * Matrix::Identity(n, n);
  const RiccatiSolution s = care(model.A, model.B, Q, Matrix::Identity(1, 1));
  const ComplexVector poles = eigenvalues(model.A - model.B * s.K, "test", "A - B K");
  ASSERT_EQ(s.closed_loop_poles.size(), n);
  EXPECT_LT(nearest_distance(s.closed_loop_poles, poles), kRefinedPoles);
  EXPECT_LT(nearest_distance(poles, s.closed_loop_poles), kRefinedPoles);
}

}  // namespace
}  // namespace quell
