// Definiteness of the weights and the PBH rank tests (Hautus 1969; Zhou, Doyle & Glover 1996,
// Thm. 3.2) that LQR and the Kalman filter run before their Riccati solve.
#include "quadratic_checks.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/linalg/balance.hpp"

namespace quell::control_detail {
namespace {

// Q − N R⁻¹ Nᵀ formed in floating point (and Q = Cᵀ Qy C) has rounding errors of about
// n·eps·‖Q‖ ≈ 2e-13·‖Q‖ at 800 states; a smallest eigenvalue below −1e-10·‖Q‖ is intended.
constexpr double kSemidefiniteTolerance = 1e-10;
// An eigenvalue λ is on the stability boundary when Re λ / max(1, |λ|) ≥ −1e-10 (continuous)
// or |λ| ≥ 1 − 1e-10 (discrete), the tolerance of quell::stability. The thesis's modes with
// ζ = 5e-5 have Re λ / |λ| = −5e-5: well inside.
constexpr double kBoundaryTolerance = 1e-10;
// [A − λI, B] (each block normalized to unit Frobenius norm) is rank deficient when
// σ_min / σ_max ≤ 1e-10: an exactly uncontrollable mode gives ~1e-16, a mode reachable through
// an input of relative size 1e-10 or less is not stabilizable in any useful sense.
constexpr double kRankTolerance = 1e-10;

// How far λ lies outside the stability region (> 0 unstable), relative as quell::stability.
double boundary_margin(Complex lambda, Time time) {
  if (time == Time::discrete) return std::abs(lambda) - 1.0;
  return lambda.real() / std::max(1.0, std::abs(lambda));
}

// "λ = −0.5+2i (2.06 rad/s)"; discrete: "z = ... (ω = |log z|/Ts rad/s)".
std::string describe_mode(Complex lambda, Time time, double Ts) {
  const double omega = time == Time::discrete ? std::abs(std::log(lambda)) / Ts : std::abs(lambda);
  return fmt::format("the mode at {} = {:.6g}{:+.6g}i ({:.6g} rad/s)",
                     time == Time::discrete ? "z" : "lambda", lambda.real(), lambda.imag(), omega);
}

// The state in which the (complex) vector w is largest.
std::string dominant_state(const ComplexVector& w, const std::vector<std::string>& names) {
  Eigen::Index k = 0;
  w.cwiseAbs().maxCoeff(&k);
  return names.at(static_cast<std::size_t>(k));
}

double frobenius_or_one(const Matrix& M) {
  const double norm = M.norm();
  return norm > 0.0 ? norm : 1.0;
}

// The smallest singular value of M relative to its largest, and the singular vector (left:
// `left` = true, of a wide M; right otherwise) that belongs to it.
struct RankDefect {
  double ratio;
  ComplexVector vector;
};

RankDefect rank_defect(const ComplexMatrix& M, bool left) {
  const Eigen::BDCSVD<ComplexMatrix> svd(M, left ? Eigen::ComputeThinU : Eigen::ComputeThinV);
  const Vector& sigma = svd.singularValues();
  const Eigen::Index last = sigma.size() - 1;
  // Relative to max(σ₁, 1): the blocks of M are scaled to the size of the problem (norm ≤ 1), so a
  // block that is small against it counts as rank-deficient even when it is the only one (n = 1).
  const double ratio = sigma(last) / std::max(sigma(0), 1.0);
  return {ratio,
          left ? ComplexVector(svd.matrixU().col(last)) : ComplexVector(svd.matrixV().col(last))};
}

ComplexVector eigenvalues(const Matrix& A, const char* routine) {
  const Eigen::EigenSolver<Matrix> solver(A, /*computeEigenvectors=*/false);
  require<NumericalError>(solver.info() == Eigen::Success,
                          "{}: the QR algorithm did not converge on the {}x{} matrix A", routine,
                          A.rows(), A.cols());
  return solver.eigenvalues();
}

// A and B in the coordinates x = D x̃ of balancing_scales(A): Ã = D⁻¹AD, B̃ = D⁻¹B, C̃ = CD
// (for the weight, Q̃ = DQD); the ranks of the PBH matrices are unchanged, their conditioning is
// that of the balanced modal blocks (~ω instead of ~ω²).
struct Balanced {
  Vector d;
  Matrix A;
};

Balanced balanced(const Matrix& A) {
  const Vector d = balancing_scales(A);
  return {d, d.cwiseInverse().asDiagonal() * A * d.asDiagonal()};
}

void require_shape(const char* routine, const char* name, const Matrix& M, Eigen::Index rows,
                   Eigen::Index cols) {
  require(M.rows() == rows && M.cols() == cols, "{}: {} must be {}x{}, got {}x{}", routine, name,
          rows, cols, M.rows(), M.cols());
  require(M.allFinite(), "{}: {} has non-finite entries (NaN or Inf)", routine, name);
}

}  // namespace

void require_weight_shapes(const ProblemWords& words, Eigen::Index n, Eigen::Index m,
                           const Matrix& Q, const Matrix& R, const Matrix& N) {
  require_shape(words.routine, words.Q, Q, n, n);
  require_shape(words.routine, words.R, R, m, m);
  if (N.size() != 0) require_shape(words.routine, words.N, N, n, m);
}

void require_positive_definite(const char* routine, const char* name, const Matrix& M) {
  if (M.size() == 0) return;
  const double smallest =
      Eigen::SelfAdjointEigenSolver<Matrix>(M, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
  require(smallest > 0.0,
          "{}: {} must be positive definite, its smallest eigenvalue is {:.6g} ({}x{})", routine,
          name, smallest, M.rows(), M.cols());
}

void require_semidefinite_cost(const ProblemWords& words, const Matrix& Q, const Matrix& R,
                               const Matrix& N) {
  if (Q.size() == 0) return;
  const Matrix cost = N.size() == 0 ? Q : Matrix(Q - N * R.llt().solve(N.transpose()));
  const Vector eigenvalues =
      Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (cost + cost.transpose()), Eigen::EigenvaluesOnly)
          .eigenvalues();
  // Relative to the terms of the difference as well: a Q that N R⁻¹ Nᵀ cancels leaves rounding
  // of either sign, which is not indefiniteness.
  const double largest =
      std::max(eigenvalues.cwiseAbs().maxCoeff(), N.size() == 0 ? 0.0 : Q.norm());
  const std::string name =
      N.size() == 0 ? std::string(words.Q)
                    : fmt::format("{} - {} {}^-1 ({})^T", words.Q, words.N, words.R, words.N);
  require(eigenvalues.minCoeff() >= -kSemidefiniteTolerance * largest,
          "{}: {} must be positive semidefinite, its smallest eigenvalue is {:.6g} (largest "
          "magnitude {:.6g})",
          words.routine, name, eigenvalues.minCoeff(), largest);
}

void require_stabilizable(const ProblemWords& words, Time time, const Matrix& A, const Matrix& B,
                          const std::vector<std::string>& state_names, double Ts) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n == 0) return;
  const Balanced bal = balanced(A);
  const Matrix Bb = bal.d.cwiseInverse().asDiagonal() * B;
  const double a_scale = frobenius_or_one(bal.A), b_scale = frobenius_or_one(Bb);
  for (const Complex& lambda : eigenvalues(bal.A, words.routine)) {
    if (boundary_margin(lambda, time) < -kBoundaryTolerance) continue;
    ComplexMatrix pbh(n, n + m);
    pbh.leftCols(n) = (bal.A.cast<Complex>() - lambda * ComplexMatrix::Identity(n, n)) / a_scale;
    pbh.rightCols(m) = Bb.cast<Complex>() / b_scale;
    const RankDefect defect = rank_defect(pbh, /*left=*/true);
    // w̃ᴴ[Ã − λI, B̃] = 0 means wᴴ[A − λI, B] = 0 for w = D⁻¹ w̃.
    const ComplexVector w = bal.d.cwiseInverse().cast<Complex>().asDiagonal() * defect.vector;
    require(defect.ratio > kRankTolerance,
            "{}: {} is not {}: {} is not {} from {} (PBH null vector largest at state {}; test "
            "sigma_min/sigma_max = {:.3g} <= {:.0e})",
            words.routine, words.pair, words.stabilizable, describe_mode(lambda, time, Ts),
            words.stabilizable, words.signals, dominant_state(w, state_names), defect.ratio,
            kRankTolerance);
  }
}

void require_no_unweighted_boundary_mode(const ProblemWords& words, Time time, const Matrix& A,
                                         const Matrix& B, const Matrix& Q, const Matrix& R,
                                         const Matrix& N,
                                         const std::vector<std::string>& state_names, double Ts) {
  const Eigen::Index n = A.rows();
  if (n == 0) return;
  const bool cross = N.size() != 0;
  const Eigen::LLT<Matrix> R_cholesky(R);
  const Matrix A_tilde = cross ? Matrix(A - B * R_cholesky.solve(N.transpose())) : A;
  const Matrix Q_tilde = cross ? Matrix(Q - N * R_cholesky.solve(N.transpose())) : Q;
  const Balanced bal = balanced(A_tilde);
  const Matrix Qb = bal.d.asDiagonal() * Q_tilde * bal.d.asDiagonal();
  // Q̃ is scaled by the size of the terms it is made of, so that a Q that N R⁻¹ Nᵀ cancels to
  // rounding level counts as zero (not as a unit weight).
  const double a_scale = frobenius_or_one(bal.A),
               q_scale = std::max(frobenius_or_one(Qb),
                                  frobenius_or_one(bal.d.asDiagonal() * Q * bal.d.asDiagonal()));
  for (const Complex& lambda : eigenvalues(bal.A, words.routine)) {
    if (std::abs(boundary_margin(lambda, time)) > kBoundaryTolerance) continue;
    ComplexMatrix pbh(2 * n, n);
    pbh.topRows(n) = (bal.A.cast<Complex>() - lambda * ComplexMatrix::Identity(n, n)) / a_scale;
    pbh.bottomRows(n) = Qb.cast<Complex>() / q_scale;
    const RankDefect defect = rank_defect(pbh, /*left=*/false);
    // [Ã − λI; Q̃] ṽ = 0 in balanced coordinates means v = D ṽ in the original ones.
    const ComplexVector v = bal.d.cast<Complex>().asDiagonal() * defect.vector;
    require(
        defect.ratio > kRankTolerance,
        "{}: {} on the {} is {} (PBH null vector largest at state {}; test sigma_min/sigma_max = "
        "{:.3g} <= {:.0e}), so no stabilizing solution exists: weight it",
        words.routine, describe_mode(lambda, time, Ts),
        time == Time::discrete ? "unit circle" : "imaginary axis", words.unobserved,
        dominant_state(v, state_names), defect.ratio, kRankTolerance);
  }
}

}  // namespace quell::control_detail
