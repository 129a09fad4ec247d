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

#include "quell/linalg/symmetric_product.hpp"

namespace quell::detail {
namespace {

using Index = Eigen::Index;

// Arnoldi stops when every wanted Ritz value is this accurate (relative); Rayleigh–Ritz then
// squares the error of the values.
constexpr double kArnoldiTolerance = 1e-12;
constexpr Index kArnoldiMaxRestarts = 1000;
// Above this relative residual of Wc Wo T = T Σ² the dense path is taken instead.
constexpr double kResidualLimit = 1e-9;

// The Gramians and the diagonal scaling D of the scaled product P̂ Q̂ = D Wc Wo D⁻¹ (P̂ = D Wc D,
// Q̂ = D⁻¹ Wo D⁻¹), applied without forming P̂ or Q̂: two n×n copies cost more than the O(n) scalings
// of the vectors they multiply.
struct ScaledGramians {
  const Matrix& Wc;
  const Matrix& Wo;
  Vector d, d_inv;

  // Q̂ X and P̂ X (X n×k).
  Matrix Q_times(const Matrix& X) const {
    return d_inv.asDiagonal() * symmetric_times(Wo, d_inv.asDiagonal() * X);
  }
  Matrix P_times(const Matrix& X) const {
    return d.asDiagonal() * symmetric_times(Wc, d.asDiagonal() * X);
  }
};

// y = P̂ Q̂ x = D Wc Wo D⁻¹ x for Spectra (similar to Wc Wo).
class ScaledGramianProduct {
 public:
  using Scalar = double;
  explicit ScaledGramianProduct(const ScaledGramians& g)
      : g_(g), work_(g.d.size()), work2_(g.d.size()) {}
  Index rows() const { return g_.d.size(); }
  Index cols() const { return g_.d.size(); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Vector> x(x_in, rows());
    Eigen::Map<Vector> y(y_out, rows());
    work_ = g_.d_inv.cwiseProduct(x);
    symmetric_times(g_.Wo, work_, work2_);
    symmetric_times(g_.Wc, work2_, y);
    y.array() *= g_.d.array();
  }

 private:
  const ScaledGramians& g_;
  mutable Vector work_, work2_;
};

// An orthonormal basis of the span of the k dominant Ritz vectors of P̂ Q̂ (real: the eigenvalues
// of a product of two symmetric semidefinite matrices are real and ≥ 0).
std::optional<Matrix> dominant_subspace(const ScaledGramians& g, Index k) {
  const Index n = g.d.size();
  ScaledGramianProduct op(g);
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
  const ScaledGramians g{Wc, Wo, d, d.cwiseInverse()};
  const std::optional<Matrix> X = dominant_subspace(g, k);
  if (!X) return std::nullopt;

  // Rayleigh–Ritz in the Q̂ inner product: (Xᵀ Q̂ P̂ Q̂ X) z = σ² (Xᵀ Q̂ X) z.
  const Matrix QX = g.Q_times(*X);
  const Matrix PQX = g.P_times(QX);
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
  const Matrix QT = g.Q_times(That);
  const Matrix residual = g.P_times(QT) - That * lambda.asDiagonal();
  // ‖P̂Q̂‖_F ≤ ‖P̂‖_F‖Q̂‖_F, with ‖S W S‖_F² = Σᵢⱼ Wᵢⱼ² sᵢ² sⱼ² (S = diag(s)).
  const auto scaled_norm = [](const Matrix& W, const Vector& s) {
    const Vector s2 = s.cwiseAbs2();
    double sum = 0.0;
    for (Index j = 0; j < W.cols(); ++j) sum += s2(j) * W.col(j).cwiseAbs2().dot(s2);
    return std::sqrt(sum);
  };
  const double scale = scaled_norm(Wc, g.d) * scaled_norm(Wo, g.d_inv) * That.norm();
  b.residual = scale > 0.0 ? residual.norm() / scale : 0.0;
  if (!(b.residual <= kResidualLimit)) return std::nullopt;
  // Back to the original coordinates: x̂ = D x, so T = D⁻¹ T̂ and Tinv = Σ⁻¹ T̂ᵀ Q̂ D = Σ⁻¹ (Q̂T̂)ᵀ D.
  b.T = g.d_inv.asDiagonal() * That;
  b.Tinv = b.sigma.cwiseInverse().asDiagonal() * QT.transpose() * g.d.asDiagonal();
  b.trace = (Wc.array() * Wo.array()).sum();  // trace(Wc Wo) = Σᵢⱼ Wcᵢⱼ Woⱼᵢ, Wo symmetric
  return b;
}

}  // namespace quell::detail
