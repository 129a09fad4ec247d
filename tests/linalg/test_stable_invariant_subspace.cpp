// Tests of the blocked reordering of a real Schur form (stable_invariant_subspace, Kressner 2006)
// on matrices M = Z T Zᵀ built from a chosen quasi-triangular T: the stable eigenvalues are known
// in closed form, the subspace is checked by its invariance residual and its orthonormality.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "linalg/stable_invariant_subspace.hpp"
#include "test_systems.hpp"

namespace quell {
namespace {

// Backward-stable orthogonal transformations of an N = 300 matrix of norm ~3: a few hundred
// rounding errors relative to ‖M‖.
constexpr double kInvarianceTolerance = 1e-12;
// Eigenvalues of the projected matrix against the chosen ones: separated by ≥ 0.0095, so moved
// by about ‖backward error‖ / gap ~ 1e-13 times the non-normality of T; 1e-9 leaves room for it.
constexpr double kEigenvalueTolerance = 1e-9;

struct SchurCase {
  Matrix T, Z;
  std::vector<Complex> stable;  // the chosen eigenvalues with Re < 0
};

// `pattern` lists the diagonal blocks from the top: 'r' a real eigenvalue, 'c' a complex pair;
// block b has real part ±(0.1 + 1.9 b / blocks), negative where stable_at[b], so any two
// eigenvalues are at least 1.9 / blocks apart; imaginary parts 0.1 .. 3, a random strictly
// upper part, a random orthogonal Z (seeded).
SchurCase schur_case(const std::string& pattern, const std::vector<bool>& stable_at,
                     unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> frequency(0.1, 3.0), ratio_offset(0.5, 2.0);
  const double blocks = static_cast<double>(pattern.size());
  Eigen::Index n = 0;
  for (const char block : pattern) n += block == 'c' ? 2 : 1;
  SchurCase c{testing::random_matrix(n, n, seed + 1), Matrix(), {}};
  c.T = c.T.triangularView<Eigen::StrictlyUpper>();
  Eigen::Index k = 0;
  for (std::size_t b = 0; b < pattern.size(); ++b) {
    const double re = (stable_at[b] ? -1.0 : 1.0) * (0.1 + 1.9 * static_cast<double>(b) / blocks);
    if (pattern[b] == 'r') {
      c.T(k, k) = re;
      if (re < 0.0) c.stable.emplace_back(re, 0.0);
      k += 1;
      continue;
    }
    // Standardized pair: [re β; −γ re] with βγ > 0 has eigenvalues re ± i√(βγ).
    const double im = frequency(generator), ratio = ratio_offset(generator);
    c.T(k, k) = c.T(k + 1, k + 1) = re;
    c.T(k, k + 1) = im * ratio;
    c.T(k + 1, k) = -im / ratio;
    if (re < 0.0) {
      c.stable.emplace_back(re, im);
      c.stable.emplace_back(re, -im);
    }
    k += 2;
  }
  c.Z = Eigen::HouseholderQR<Matrix>(testing::random_matrix(n, n, seed + 2)).householderQ();
  return c;
}

bool by_real_then_imaginary(const Complex& a, const Complex& b) {
  return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
}

// Oracle: the chosen stable eigenvalues (closed form) against those of UᵀMU, computed by Eigen;
// UᵀU = I and the invariance residual ‖MU − U(UᵀMU)‖ / ‖M‖ (independent of the reordering).
void expect_stable_subspace(const SchurCase& c) {
  const Matrix M = c.Z * c.T * c.Z.transpose();
  const Matrix U = linalg_detail::stable_invariant_subspace("test", c.T, c.Z);
  ASSERT_EQ(static_cast<std::size_t>(U.cols()), c.stable.size());
  const Eigen::Index m = U.cols();
  EXPECT_LT((U.transpose() * U - Matrix::Identity(m, m)).norm(), kInvarianceTolerance);
  const Matrix projected = U.transpose() * M * U;
  EXPECT_LT((M * U - U * projected).norm() / M.norm(), kInvarianceTolerance);
  const ComplexVector values = Eigen::EigenSolver<Matrix>(projected, false).eigenvalues();
  std::vector<Complex> found(values.begin(), values.end()), expected = c.stable;
  std::sort(found.begin(), found.end(), by_real_then_imaginary);
  std::sort(expected.begin(), expected.end(), by_real_then_imaginary);
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_LT(std::abs(found[i] - expected[i]), kEigenvalueTolerance) << "eigenvalue " << i;
}

// 180 blocks (about 270 rows: several windows of 64 and chunks of 32), real and complex mixed,
// stable and unstable alternating: every stable block moves, chunk after chunk.
TEST(StableInvariantSubspace, AlternatingBlocksManyWindows) {
  std::string pattern;
  std::vector<bool> stable_at;
  for (int b = 0; b < 180; ++b) {
    pattern += b % 3 == 1 ? 'c' : 'r';
    stable_at.push_back(b % 2 == 1);
  }
  expect_stable_subspace(schur_case(pattern, stable_at, 11u));
}

// All stable blocks below all unstable ones (150 rows each): the longest moves, each chunk
// crossing every unstable eigenvalue.
TEST(StableInvariantSubspace, StableBlocksLastMoveFarthest) {
  std::string pattern;
  std::vector<bool> stable_at;
  for (int b = 0; b < 200; ++b) {
    pattern += b % 4 == 0 ? 'c' : 'r';
    stable_at.push_back(b >= 100);
  }
  expect_stable_subspace(schur_case(pattern, stable_at, 21u));
}

// Already ordered, and nothing stable: no window at all; the basis is the leading Schur vectors
// (exactly), or empty.
TEST(StableInvariantSubspace, OrderedAndEmptyCases) {
  const SchurCase ordered = schur_case("rcrrcr", {true, true, true, false, false, false}, 31u);
  const Matrix U = linalg_detail::stable_invariant_subspace("test", ordered.T, ordered.Z);
  EXPECT_EQ(U, ordered.Z.leftCols(4));
  const SchurCase unstable = schur_case("rcr", {false, false, false}, 41u);
  EXPECT_EQ(linalg_detail::stable_invariant_subspace("test", unstable.T, unstable.Z).cols(), 0);
}

}  // namespace
}  // namespace quell
