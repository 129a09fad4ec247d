// Leading balanced states by a Krylov method on Wc·Wo: implicitly restarted Arnoldi (Lehoucq &
// Sorensen, SIAM J. Matrix Anal. Appl. 17, 1996; Spectra's GenEigsSolver), then Rayleigh–Ritz in
// the Wo inner product, in which Wc·Wo is self-adjoint (Antoulas, Approximation of Large-Scale
// Dynamical Systems, SIAM 2005, §7.1: the balancing transformation diagonalizes Wc·Wo).
#include "leading_balancing.hpp"

#include <Spectra/GenEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace quell::detail {
namespace {

using Index = Eigen::Index;

// Arnoldi stops when every wanted Ritz value is this accurate (relative); Rayleigh–Ritz then
// squares the error of the values.
constexpr double kArnoldiTolerance = 1e-12;
constexpr Index kArnoldiMaxRestarts = 1000;
// Above this relative residual of Wc Wo T = T Σ² the dense path is taken instead.
constexpr double kResidualLimit = 1e-9;

// y = P̂ Q̂ x for Spectra, P̂ = D Wc D and Q̂ = D⁻¹ Wo D⁻¹ (the same product, similar to Wc Wo).
class ScaledGramianProduct {
 public:
  using Scalar = double;
  ScaledGramianProduct(const Matrix& P, const Matrix& Q) : P_(P), Q_(Q), work_(P.rows()) {}
  Index rows() const { return P_.rows(); }
  Index cols() const { return P_.rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Vector> x(x_in, rows());
    Eigen::Map<Vector> y(y_out, rows());
    work_.noalias() = Q_.selfadjointView<Eigen::Lower>() * x;
    y.noalias() = P_.selfadjointView<Eigen::Lower>() * work_;
  }

 private:
  const Matrix& P_;
  const Matrix& Q_;
  mutable Vector work_;
};

// An orthonormal basis of the span of the k dominant Ritz vectors of P̂ Q̂ (real: the eigenvalues
// of a product of two symmetric semidefinite matrices are real and ≥ 0).
std::optional<Matrix> dominant_subspace(const Matrix& P, const Matrix& Q, Index k) {
  const Index n = P.rows();
  ScaledGramianProduct op(P, Q);
  const Index ncv = std::min(n, std::max<Index>(2 * k + 1, k + 20));
  Spectra::GenEigsSolver<ScaledGramianProduct> arnoldi(op, k, ncv);
  arnoldi.init();
  arnoldi.compute(Spectra::SortRule::LargestMagn, kArnoldiMaxRestarts, kArnoldiTolerance);
  if (arnoldi.info() != Spectra::CompInfo::Successful) return std::nullopt;
  const Matrix X = arnoldi.eigenvectors().real();
  Eigen::HouseholderQR<Matrix> qr(X);
  return Matrix(qr.householderQ() * Matrix::Identity(n, k));
}

}  // namespace

std::optional<LeadingBalancing> leading_balancing(const Matrix& Wc, const Matrix& Wo, Index k) {
  const Index n = Wc.rows();
  if (k <= 0 || k >= n - 1) return std::nullopt;
  const Vector p = Wc.diagonal(), q = Wo.diagonal();
  if ((p.array() <= 0.0).any() || (q.array() <= 0.0).any()) return std::nullopt;
  // D = (q/p)^{1/4} equalizes the diagonals, D Wc D and D⁻¹ Wo D⁻¹ both √(pᵢqᵢ): for a lightly
  // damped modal model this is nearly balanced already, so the scaled product is close to normal.
  const Vector d = (q.array() / p.array()).pow(0.25);
  const Matrix P = d.asDiagonal() * Wc * d.asDiagonal();
  const Matrix Q = d.cwiseInverse().asDiagonal() * Wo * d.cwiseInverse().asDiagonal();
  const std::optional<Matrix> X = dominant_subspace(P, Q, k);
  if (!X) return std::nullopt;

  // Rayleigh–Ritz in the Q̂ inner product: (Xᵀ Q̂ P̂ Q̂ X) z = σ² (Xᵀ Q̂ X) z.
  const Matrix QX = Q.selfadjointView<Eigen::Lower>() * *X;
  const Matrix PQX = P.selfadjointView<Eigen::Lower>() * QX;
  const Matrix M = X->transpose() * QX;
  const Matrix K = QX.transpose() * PQX;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> rr(0.5 * (K + K.transpose()),
                                                            0.5 * (M + M.transpose()));
  if (rr.info() != Eigen::Success || rr.eigenvalues().maxCoeff() <= 0.0) return std::nullopt;
  // Descending; Zᵀ M Z = I, so T̂ = X Z Σ^{1/2} has T̂ᵀ Q̂ T̂ = Σ.
  const Vector lambda = rr.eigenvalues().reverse();
  if (lambda(k - 1) <= 0.0) return std::nullopt;
  const Matrix Z = rr.eigenvectors().rowwise().reverse();
  LeadingBalancing b;
  b.sigma = lambda.cwiseSqrt();
  const Matrix That = *X * Z * b.sigma.cwiseSqrt().asDiagonal();
  const Matrix residual =
      P.selfadjointView<Eigen::Lower>() * (Q.selfadjointView<Eigen::Lower>() * That) -
      That * lambda.asDiagonal();
  const double scale = P.norm() * Q.norm() * That.norm();  // ‖P̂Q̂‖_F ≤ ‖P̂‖_F‖Q̂‖_F
  b.residual = scale > 0.0 ? residual.norm() / scale : 0.0;
  if (!(b.residual <= kResidualLimit)) return std::nullopt;
  // Back to the original coordinates: x̂ = D x, so T = D⁻¹ T̂ and Tinv = Σ⁻¹ T̂ᵀ Q̂ D.
  b.T = d.cwiseInverse().asDiagonal() * That;
  b.Tinv = b.sigma.cwiseInverse().asDiagonal() * (That.transpose() * Q) * d.asDiagonal();
  b.trace = (P.array() * Q.array()).sum();  // trace(P̂Q̂) = Σᵢⱼ P̂ᵢⱼ Q̂ⱼᵢ, Q̂ symmetric
  return b;
}

}  // namespace quell::detail
