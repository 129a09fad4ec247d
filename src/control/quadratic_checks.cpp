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
#include "quell/linalg/eigenvalues.hpp"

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
// require_stabilizable divides each row of [Ã − λI, B̃] by the size of its terms, but by no less
// than 1e-4 times the largest row's: rounding of relative size eps ≈ 2.2e-16 in a row (λ's error
// included) then grows to 2.2e-12 at most, 45 times below kRankTolerance, so a row that the shift
// cancels to rounding (an uncontrollable decoupled state) still counts as zero.
constexpr double kRowFloor = 1e-4;
// Eigenvalues closer than this (relative to max(1, |λ|)) are one PBH test: the test is a property
// of λ, not of its multiplicity (a rigid mode's double eigenvalue at 0 comes out as two values
// ~1e-8 apart), and the rank of [A − λ̄I, B] is that of [A − λI, B] for a real pair.
constexpr double kSameEigenvalue = 1e-6;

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

// The singular values first (real arithmetic for a real λ); the singular vector, for the message,
// only when the test fails: at 800 states a complex SVD with vectors costs ~3 s, values only
// ~0.3 s. The ratio is relative to max(σ₁, 1): the blocks of M are scaled to the size of the
// problem (norm ≤ 1), so a block that is small against it counts as rank-deficient even when it
// is the only one (n = 1).
template <class MatrixType>
RankDefect rank_defect(const MatrixType& M, bool left) {
  const Vector sigma = Eigen::BDCSVD<MatrixType>(M).singularValues();
  const double ratio = sigma(sigma.size() - 1) / std::max(sigma(0), 1.0);
  if (ratio > kRankTolerance) return {ratio, ComplexVector()};
  const Eigen::BDCSVD<MatrixType> svd(M, left ? Eigen::ComputeThinU : Eigen::ComputeThinV);
  const Eigen::Index last = sigma.size() - 1;
  return {ratio, left ? ComplexVector(svd.matrixU().col(last).template cast<Complex>())
                      : ComplexVector(svd.matrixV().col(last).template cast<Complex>())};
}

// [A − λI, other] (left: other has n rows) or [A − λI; other] (other has n columns), the blocks
// divided by their scales.
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> pbh_matrix(const Matrix& A,
                                                                 const Matrix& other, Scalar lambda,
                                                                 double a_scale, double other_scale,
                                                                 bool left) {
  using M = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Index n = A.rows();
  M shifted = A.cast<Scalar>();
  shifted.diagonal().array() -= lambda;
  M pbh = left ? M(n, n + other.cols()) : M(n + other.rows(), n);
  pbh << shifted / a_scale, other.cast<Scalar>() / other_scale;
  return pbh;
}

RankDefect pbh_defect(const Matrix& A, const Matrix& other, Complex lambda, double a_scale,
                      double other_scale, bool left) {
  if (lambda.imag() == 0.0)
    return rank_defect(pbh_matrix(A, other, lambda.real(), a_scale, other_scale, left), left);
  return rank_defect(pbh_matrix(A, other, lambda, a_scale, other_scale, left), left);
}

// The row scales of the PBH matrix [A − λI, B]: row i's size ‖[A_i, B_i]‖ + |λ|, the size of its
// terms rather than of their difference, floored at kRowFloor times the largest. A row scaling
// keeps the rank, and it removes the scale of each state that balancing A cannot fix: A's blocks
// that do not feed each other (the modes of a modal model, a weight driven by u that does not feed
// back) keep a free scale each, which only B's rows then show, and a block whose B rows are large
// (makeweight's B = [3000; 67082]) would otherwise make a mode of another block look unreachable.
Vector pbh_row_scales(const Matrix& A, const Matrix& B, Complex lambda) {
  const Eigen::Index n = A.rows();
  Vector scales(n);
  for (Eigen::Index i = 0; i < n; ++i)
    scales(i) = std::hypot(A.row(i).norm(), B.row(i).norm()) + std::abs(lambda);
  const double floor = kRowFloor * scales.maxCoeff();
  return scales.cwiseMax(floor > 0.0 ? floor : 1.0);
}

// The PBH test of (A, B) at λ with the rows of [A − λI, B] divided by pbh_row_scales; the vector of
// a defect is w of wᴴ[A − λI, B] = 0 (the row scaling undone).
RankDefect row_scaled_pbh_defect(const Matrix& A, const Matrix& B, Complex lambda) {
  const Vector scales = pbh_row_scales(A, B, lambda);
  const Matrix A_rows = scales.cwiseInverse().asDiagonal() * A;
  const Matrix B_rows = scales.cwiseInverse().asDiagonal() * B;
  // (A − λI)/s row-wise is A/s − λ diag(1/s): pbh_matrix shifts by a scalar, so shift here.
  const auto scaled = [&](auto shift) {
    using Scalar = decltype(shift);
    using M = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    M pbh(A.rows(), A.cols() + B.cols());
    pbh << A_rows.cast<Scalar>(), B_rows.cast<Scalar>();
    pbh.leftCols(A.cols()).diagonal() -= shift * scales.cwiseInverse().cast<Scalar>();
    return pbh;
  };
  const RankDefect defect = lambda.imag() == 0.0 ? rank_defect(scaled(lambda.real()), /*left=*/true)
                                                 : rank_defect(scaled(lambda), /*left=*/true);
  if (defect.vector.size() == 0) return defect;
  const ComplexVector w = scales.cwiseInverse().cast<Complex>().asDiagonal() * defect.vector;
  return {defect.ratio, w};
}

// The eigenvalues of A that `keep` selects, one of each conjugate pair (Im λ ≥ 0) and one of
// each cluster within kSameEigenvalue: the λ at which a PBH test is needed.
template <class Keep>
std::vector<Complex> distinct_eigenvalues(const Matrix& A, const char* routine, Keep keep) {
  std::vector<Complex> distinct;
  for (const Complex& lambda : eigenvalues(A, routine, "A")) {
    const Complex upper(lambda.real(), std::abs(lambda.imag()));
    if (!keep(upper)) continue;
    const bool seen = std::any_of(distinct.begin(), distinct.end(), [&](const Complex& mu) {
      return std::abs(upper - mu) <= kSameEigenvalue * std::max(1.0, std::abs(upper));
    });
    if (!seen) distinct.push_back(upper);
  }
  return distinct;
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
  const Matrix symmetric = 0.5 * (cost + cost.transpose());
  // The test below passes whenever symmetric + τI is positive definite for τ = the tolerance
  // times a lower bound of `largest` (max |diagonal entry| ≤ max |λ|, and ‖Q‖_F with a cross
  // term): a Cholesky factorization (n³/3 flops) decides that, and the eigenvalues (Eigen's
  // tridiagonalization, ~4 times the work) are computed only when it fails, for the test and
  // its message.
  const double bound =
      std::max(symmetric.diagonal().cwiseAbs().maxCoeff(), N.size() == 0 ? 0.0 : Q.norm());
  Matrix shifted = symmetric;
  shifted.diagonal().array() += kSemidefiniteTolerance * bound;
  if (bound > 0.0 && Eigen::LLT<Matrix>(shifted).info() == Eigen::Success) return;
  const Vector eigenvalues =
      Eigen::SelfAdjointEigenSolver<Matrix>(symmetric, Eigen::EigenvaluesOnly).eigenvalues();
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
  if (A.rows() == 0) return;
  const Balanced bal = balanced(A);
  const Matrix Bb = bal.d.cwiseInverse().asDiagonal() * B;
  const double a_scale = frobenius_or_one(bal.A), b_scale = frobenius_or_one(Bb);
  const auto outside = [time](Complex lambda) {
    return boundary_margin(lambda, time) >= -kBoundaryTolerance;
  };
  for (const Complex& lambda : distinct_eigenvalues(bal.A, words.routine, outside)) {
    // Two diagonal scalings of the same matrix (the rank is that of [A − λI, B] in both, and
    // neither amplifies rounding beyond kRankTolerance): the blocks normalized as a whole, and
    // the rows. A mode is unreachable only when both find the matrix rank deficient: the rows
    // remove the states' scales (a weight's large B), the blocks keep a row that holds only
    // small entries of B (a barely measured rigid mode) against the floor of the rows.
    if (pbh_defect(bal.A, Bb, lambda, a_scale, b_scale, /*left=*/true).ratio > kRankTolerance)
      continue;
    const RankDefect defect = row_scaled_pbh_defect(bal.A, Bb, lambda);
    if (defect.ratio > kRankTolerance) continue;
    // w̃ᴴ[Ã − λI, B̃] = 0 means wᴴ[A − λI, B] = 0 for w = D⁻¹ w̃.
    const ComplexVector w = bal.d.cwiseInverse().cast<Complex>().asDiagonal() * defect.vector;
    throw InvalidArgument(fmt::format(
        "{}: {} is not {}: {} is not {} from {} (PBH null vector largest at state {}; test "
        "sigma_min/sigma_max = {:.3g} <= {:.0e})",
        words.routine, words.pair, words.stabilizable, describe_mode(lambda, time, Ts),
        words.stabilizable, words.signals, dominant_state(w, state_names), defect.ratio,
        kRankTolerance));
  }
}

void require_no_unweighted_boundary_mode(const ProblemWords& words, Time time, const Matrix& A,
                                         const Matrix& B, const Matrix& Q, const Matrix& R,
                                         const Matrix& N,
                                         const std::vector<std::string>& state_names, double Ts) {
  if (A.rows() == 0) return;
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
  const auto on_boundary = [time](Complex lambda) {
    return std::abs(boundary_margin(lambda, time)) <= kBoundaryTolerance;
  };
  for (const Complex& lambda : distinct_eigenvalues(bal.A, words.routine, on_boundary)) {
    const RankDefect defect = pbh_defect(bal.A, Qb, lambda, a_scale, q_scale, /*left=*/false);
    if (defect.ratio > kRankTolerance) continue;
    // [Ã − λI; Q̃] ṽ = 0 in balanced coordinates means v = D ṽ in the original ones.
    const ComplexVector v = bal.d.cast<Complex>().asDiagonal() * defect.vector;
    throw InvalidArgument(fmt::format(
        "{}: {} on the {} is {} (PBH null vector largest at state {}; test sigma_min/sigma_max = "
        "{:.3g} <= {:.0e}), so no stabilizing solution exists: weight it",
        words.routine, describe_mode(lambda, time, Ts),
        time == Time::discrete ? "unit circle" : "imaginary axis", words.unobserved,
        dominant_state(v, state_names), defect.ratio, kRankTolerance));
  }
}

}  // namespace quell::control_detail
