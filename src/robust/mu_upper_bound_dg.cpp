// quell's own D/G upper bound on μ for any block structure, repeated scalars included: the least
// β with Mᴴ X_c M + j(G M − Mᴴ Gᴴ) − β² X_r ≤ 0 over Hermitian X_i > 0 commuting with the
// structure and Hermitian G_i on the real blocks (Packard & Doyle, Automatica 29, 1993, §9;
// Young, Newlin & Doyle, Int. J. Robust Nonlinear Control 5, 1995, §3). β² is the largest
// eigenvalue of a pencil, a quasi-convex, non-smooth function of (X, G); it is minimized by BFGS
// on its entropic smoothing t·log Σ exp(λ_k / t) (Nesterov, "Smoothing technique and its
// applications in semidefinite optimization", Math. Program. 110, 2007), t decreasing, X_i =
// L_i L_iᴴ with L_i lower triangular of positive diagonal. Every iterate certifies a bound; the
// least exact one is returned.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "robust/mu_bounds.hpp"

namespace quell::robust_detail {
namespace {

// The temperatures of the smoothing, relative to σ̄(M)² = 1 after scaling: the smoothed value
// exceeds λ_max by at most t·log(n), so the last stage is within 1e-8·log(n) of the non-smooth
// objective at the same scalings.
constexpr double kTemperatures[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
// BFGS iterations per temperature, and its stop: a step that changes the smoothed value by less
// than kStallTolerance (relative) three times in a row.
constexpr int kIterationsPerStage = 150;
constexpr double kStallTolerance = 1e-13;
constexpr double kArmijo = 1e-4;  // sufficient decrease of the backtracking line search
constexpr int kBacktracks = 40;
// The scalings are kept within a box: |log| of each diagonal entry of X_i (a full block's
// scale, the diagonal of L_i L_iᴴ's factor) ≤ kLogLimit and |G_i| entries ≤ kGLimit (M scaled
// to σ̄ = 1). The bound is a generalized eigenvalue of (A, X_r); with cond(X_r) ≤ e^{2·9} ≈ 7e7
// it is computed to ~1e-8 relative, where an unbounded minimization would exploit rounding
// errors of a nearly singular X_r and report a value below μ.
constexpr double kLogLimit = 9.0;
constexpr double kGLimit = 1e4;

// The real parameters: per block a log-scale (full block) or the diagonal logs and the
// strictly lower entries (re, im) of L_i, then for a real block G_i's diagonal and lower entries.
int parameter_count(const UncertaintyBlock& block) {
  if (block.kind == BlockKind::full_complex) return 1;
  const int n = block.rows, hermitian = n * n;  // n real diagonal + n(n−1) real off-diagonal
  return block.kind == BlockKind::repeated_real ? 2 * hermitian : hermitian;
}

struct Scalings {
  std::vector<ComplexMatrix> L, X, G;
};

// Hermitian n×n matrix from n² reals: diagonal first, then (re, im) of the strictly lower part.
ComplexMatrix lower_from(const double* p, int n, bool exponential_diagonal) {
  ComplexMatrix A = ComplexMatrix::Zero(n, n);
  for (int k = 0; k < n; ++k) A(k, k) = exponential_diagonal ? std::exp(p[k]) : p[k];
  int at = n;
  for (int col = 0; col < n; ++col)
    for (int row = col + 1; row < n; ++row, at += 2) A(row, col) = Complex(p[at], p[at + 1]);
  return A;
}

Scalings scalings_from(const BlockStructure& blocks, const Vector& theta) {
  Scalings s;
  const double* p = theta.data();
  for (const UncertaintyBlock& block : blocks) {
    if (block.kind == BlockKind::full_complex) {
      s.L.push_back(ComplexMatrix::Constant(1, 1, std::exp(0.5 * *p)));
      ++p;
    } else {
      s.L.push_back(lower_from(p, block.rows, true));
      p += block.rows * block.rows;
    }
    s.X.push_back(s.L.back() * s.L.back().adjoint());
    if (block.kind == BlockKind::repeated_real) {
      const ComplexMatrix lower = lower_from(p, block.rows, false);
      ComplexMatrix G = lower + lower.adjoint();
      G.diagonal() *= 0.5;
      s.G.push_back(G);
      p += block.rows * block.rows;
    } else {
      const int n = block.kind == BlockKind::full_complex ? 1 : block.rows;
      s.G.push_back(ComplexMatrix::Zero(n, n));
    }
  }
  return s;
}

bool inside_box(const BlockStructure& blocks, const Vector& theta) {
  const double* p = theta.data();
  for (const UncertaintyBlock& block : blocks) {
    const int n = block.kind == BlockKind::full_complex ? 1 : block.rows;
    const int diagonal_logs = n, rest = block.kind == BlockKind::full_complex ? 0 : n * n - n;
    for (int k = 0; k < diagonal_logs; ++k)
      if (std::abs(p[k]) > (block.kind == BlockKind::full_complex ? 2.0 : 1.0) * kLogLimit)
        return false;
    p += diagonal_logs + rest;
    if (block.kind != BlockKind::repeated_real) continue;
    for (int k = 0; k < n * n; ++k)
      if (std::abs(p[k]) > kGLimit) return false;
    p += n * n;
  }
  return true;
}

struct Smoothed {
  double value = 0.0, lambda_max = 0.0;
  Vector gradient;
};

// F_t = λ_max + t log Σ exp((λ_k − λ_max)/t) and its gradient: dλ_k = v_kᴴ (dA − λ_k dX_r) v_k
// for the X_r-normalized eigenvectors v_k, a_k = M v_k.
Smoothed smoothed_bound(const ComplexMatrix& M, const BlockStructure& blocks,
                        const std::vector<BlockOffset>& offsets, const Vector& theta, double t) {
  const Scalings s = scalings_from(blocks, theta);
  const ScaledPencil pencil = scaled_pencil(M, assemble_scalings(blocks, s.X, s.G));
  const Eigen::Index n = pencil.lambda.size();
  Smoothed out;
  out.lambda_max = pencil.lambda(n - 1);
  const Vector w0 = ((pencil.lambda.array() - out.lambda_max) / t).exp();
  const double sum = w0.sum();
  out.value = out.lambda_max + t * std::log(sum);
  const Vector w = w0 / sum;
  const ComplexMatrix A = M * pencil.V;  // a_k = M v_k as columns
  out.gradient.resize(theta.size());
  double* g = out.gradient.data();
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const UncertaintyBlock& block = blocks[i];
    const BlockOffset& at = offsets[i];
    const ComplexMatrix Va = A.middleRows(at.c, block.cols);
    const ComplexMatrix Vv = pencil.V.middleRows(at.r, block.rows);
    if (block.kind == BlockKind::full_complex) {
      double gamma = 0.0;
      for (Eigen::Index k = 0; k < n; ++k)
        gamma += w(k) * (Va.col(k).squaredNorm() - pencil.lambda(k) * Vv.col(k).squaredNorm());
      *g++ = gamma * s.X[i](0, 0).real();  // X = e^θ
      continue;
    }
    const int m = block.rows;
    // Γ = Σ w_k (a a ᴴ − λ v vᴴ) on the block; dF = 2 Re tr(Lᴴ Γ dL).
    const ComplexMatrix Gamma =
        Va * w.asDiagonal() * Va.adjoint() -
        Vv * (w.array() * pencil.lambda.array()).matrix().asDiagonal() * Vv.adjoint();
    const ComplexMatrix P = Gamma * s.L[i];
    for (int k = 0; k < m; ++k) *g++ = 2.0 * P(k, k).real() * s.L[i](k, k).real();
    for (int col = 0; col < m; ++col)
      for (int row = col + 1; row < m; ++row) {
        *g++ = 2.0 * P(row, col).real();
        *g++ = 2.0 * P(row, col).imag();
      }
    if (block.kind != BlockKind::repeated_real) continue;
    // dλ = −2 Im(vᴴ dG a): T_pq = Σ w_k conj(v_p) a_q.
    const ComplexMatrix T = Vv.conjugate() * w.asDiagonal() * Va.transpose();
    for (int k = 0; k < m; ++k) *g++ = -2.0 * T(k, k).imag();
    for (int col = 0; col < m; ++col)
      for (int row = col + 1; row < m; ++row) {
        *g++ = -2.0 * (T(row, col) + T(col, row)).imag();
        *g++ = -2.0 * (T(row, col) - T(col, row)).real();
      }
  }
  return out;
}

}  // namespace

void mu_upper_bound_dg(const ComplexMatrix& M, const BlockStructure& blocks, double lower,
                       MussvResult& result) {
  const double scale = Eigen::JacobiSVD<ComplexMatrix>(M).singularValues()(0);
  const ComplexMatrix Ms = M / scale;
  const std::vector<BlockOffset> offsets = block_offsets(blocks);
  int count = 0;
  for (const UncertaintyBlock& block : blocks) count += parameter_count(block);
  Vector theta = Vector::Zero(count), best_theta = theta;
  double best = std::numeric_limits<double>::infinity();
  const double target = std::pow(lower / scale * (1.0 + kBoundsMet), 2);
  for (const double t : kTemperatures) {
    if (best <= target) break;
    Smoothed current = smoothed_bound(Ms, blocks, offsets, theta, t);
    Matrix H = Matrix::Identity(count, count);  // inverse Hessian estimate
    int stalls = 0;
    for (int iteration = 0; iteration < kIterationsPerStage && stalls < 3 && best > target;
         ++iteration) {
      if (current.lambda_max < best) {
        best = current.lambda_max;
        best_theta = theta;
      }
      Vector direction = -H * current.gradient;
      double slope = current.gradient.dot(direction);
      if (slope >= 0.0) {  // not a descent direction: restart from steepest descent
        H.setIdentity();
        direction = -current.gradient;
        slope = -current.gradient.squaredNorm();
      }
      if (slope == 0.0) break;
      double step = 1.0;
      Smoothed trial;
      Vector next;
      bool accepted = false;
      for (int k = 0; k < kBacktracks && !accepted; ++k, step *= 0.5) {
        next = theta + step * direction;
        if (!inside_box(blocks, next)) continue;
        trial = smoothed_bound(Ms, blocks, offsets, next, t);
        accepted =
            std::isfinite(trial.value) && trial.value <= current.value + kArmijo * step * slope;
      }
      if (!accepted) break;
      const Vector ds = next - theta, dy = trial.gradient - current.gradient;
      const double sy = ds.dot(dy);
      if (sy > 0.0) {
        const Vector Hy = H * dy;
        H += ((sy + dy.dot(Hy)) / (sy * sy)) * ds * ds.transpose() -
             (Hy * ds.transpose() + ds * Hy.transpose()) / sy;
      }
      stalls =
          current.value - trial.value <= kStallTolerance * std::max(1.0, std::abs(current.value))
              ? stalls + 1
              : 0;
      theta = next;
      current = trial;
    }
    if (current.lambda_max < best) {
      best = current.lambda_max;
      best_theta = theta;
    }
    theta = best_theta;
  }
  const Scalings s = scalings_from(blocks, best_theta);
  result.upper = scale * std::sqrt(std::max(best, 0.0));
  result.D.clear();
  result.G.clear();
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Eigen::SelfAdjointEigenSolver<ComplexMatrix> eig(s.X[i]);
    result.D.push_back(eig.operatorSqrt());
    result.G.push_back(scale * s.G[i]);
  }
}

}  // namespace quell::robust_detail
