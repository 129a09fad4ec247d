// Eigenvalues of block-diagonal (modal) matrices, computed block by block, against the closed
// form of a mode and against DGEEV on the same matrix under a permutation that hides the block
// structure (a second method: the full Hessenberg QR).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/linalg/coupled_groups.hpp"
#include "quell/linalg/diagonal_blocks.hpp"
#include "quell/linalg/eigenvalues.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// Both are backward stable on blocks of norm ≤ ω²; the eigenvalues of a lightly damped block are
// well conditioned (distinct, normal up to a diagonal scaling of size ω).
constexpr double kRelativeTol = 1e-12;

std::vector<Complex> sorted(const ComplexVector& v) {
  std::vector<Complex> values(v.begin(), v.end());
  std::sort(values.begin(), values.end(), [](Complex a, Complex b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return values;
}

// Oracle: λ = −ζω ± iω√(1 − ζ²) for [0 1; −ω² −2ζω].
TEST(Eigenvalues, ModalBlockIsTheClosedForm) {
  for (const double omega : {5.0, 5e4}) {
    const double zeta = 5e-5;
    Matrix A(2, 2);
    A << 0.0, 1.0, -omega * omega, -2.0 * zeta * omega;
    const ComplexVector values = eigenvalues(A);
    const Complex expected(-zeta * omega, omega * std::sqrt(1.0 - zeta * zeta));
    EXPECT_LE(std::abs(values(0) - expected), kRelativeTol * omega) << omega;
    EXPECT_LE(std::abs(values(1) - std::conj(expected)), kRelativeTol * omega) << omega;
  }
}

// Oracle: DGEEV on P M Pᵀ (P a random permutation: the same spectrum, no longer block diagonal
// in place). The matrix has every kind of block with simple eigenvalues: light, no and heavy
// damping, a real pole, a rotation block (a rigid mode's Jordan block is defective: DGEEV's
// values for it are only √ε accurate).
TEST(Eigenvalues, BlockDiagonalMatchesDgeevOfPermutedMatrix) {
  std::mt19937 generator(2026);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const Index modes = 60, n = 2 * modes + 3;
  Matrix M = Matrix::Zero(n, n);
  for (Index k = 0; k < modes; ++k) {
    const double omega = 5.0 * std::pow(1e3, uniform(generator));
    const double zeta = k == 7 ? 0.0 : (k % 5 == 0 ? 2.0 : 5e-5);
    M.block<2, 2>(2 * k, 2 * k) << 0.0, 1.0, -omega * omega, -2.0 * zeta * omega;
  }
  M(n - 3, n - 3) = -4.0;
  M.block<2, 2>(n - 2, n - 2) << -0.5, 3.0, -2.0, -0.5;
  ASSERT_TRUE(diagonal_blocks(M).has_value());
  std::vector<Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), generator);
  const Matrix permuted = M(order, order);
  ASSERT_FALSE(diagonal_blocks(permuted).has_value());
  const std::vector<Complex> blockwise = sorted(eigenvalues(M));
  const std::vector<Complex> dgeev = sorted(eigenvalues(permuted));
  const double scale = M.cwiseAbs().maxCoeff();
  for (std::size_t k = 0; k < blockwise.size(); ++k)
    EXPECT_LE(std::abs(blockwise[k] - dgeev[k]),
              kRelativeTol * std::max(1.0, std::sqrt(scale)) * std::max(1.0, std::abs(dgeev[k])))
        << "eigenvalue " << k << ": " << blockwise[k] << " vs " << dgeev[k];
}

TEST(Eigenvalues, StructureNeedsExactZerosOutsideTheBlocks) {
  Matrix A = Matrix::Zero(4, 4);
  A.block<2, 2>(0, 0) << 0, 1, -4, -0.1;
  A.block<2, 2>(2, 2) << 0, 1, -9, -0.1;
  EXPECT_EQ(diagonal_blocks(A), (std::vector<Index>{2, 2}));
  A(0, 3) = 1e-300;
  EXPECT_FALSE(diagonal_blocks(A).has_value());
  EXPECT_FALSE(diagonal_blocks(Matrix(0, 0)).has_value());
}

// Oracle: a matrix assembled from known blocks (a 3×3 dense one coupled only through its corner
// entries, a 1×1, a 2×2 lower triangular one) splits into exactly those blocks; with a 3×3 block
// it is not modal.
TEST(Eigenvalues, DecoupledBlocksAreTheFinestSplitting) {
  Matrix A = Matrix::Zero(6, 6);
  A(0, 2) = 1.0;  // states 0 and 2 coupled, 1 in between: one block of 3
  A(1, 1) = -1.0;
  A(3, 3) = -2.0;
  A(5, 4) = 4.0;  // one entry below the diagonal couples 4 and 5
  EXPECT_EQ(decoupled_blocks(A), (std::vector<Index>{3, 1, 2}));
  EXPECT_FALSE(diagonal_blocks(A).has_value());
  EXPECT_TRUE(decoupled_blocks(Matrix(0, 0)).empty());
}

// Oracle: the definition itself — a block ends after index k exactly when the off-diagonal
// rectangles A(0..k, k+1..n) and A(k+1..n, 0..k) are zero — on random sparse matrices of many
// sizes (entries anywhere, zero columns, sizes not a multiple of the scan's four-entry steps).
TEST(Eigenvalues, DecoupledBlocksMatchTheDefinitionOnRandomSparsity) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 300; ++trial) {
    const Index n = 1 + Index(rng() % 23);
    Matrix A = Matrix::Zero(n, n);
    const int entries = int(rng() % std::uint32_t(2 * n + 1));
    for (int e = 0; e < entries; ++e) {
      const Index i = Index(rng() % std::uint32_t(n));
      const Index span = 1 + Index(rng() % 3), j = std::min(n - 1, i + Index(rng() % span));
      if (rng() % 2)
        A(i, j) = 1.0 + double(e);
      else
        A(j, i) = -0.5;
    }
    if (rng() % 5 == 0) A(0, n - 1) = 2.0;  // one far corner entry couples everything
    std::vector<Index> expected;
    Index start = 0;
    for (Index k = 0; k < n; ++k) {
      const bool ends = k == n - 1 || (A.topRightCorner(k + 1, n - k - 1).isZero(0.0) &&
                                       A.bottomLeftCorner(n - k - 1, k + 1).isZero(0.0));
      if (!ends) continue;
      expected.push_back(k - start + 1);
      start = k + 1;
    }
    ASSERT_EQ(decoupled_blocks(A), expected) << "trial " << trial << "\n" << A;
  }
}

// Oracle: the same kind of matrix with its groups interleaved ({0, 3}, {1, 4, 5}, {2}): the
// connected components of its graph, read off the entries set here.
TEST(Eigenvalues, CoupledGroupsAreTheComponentsUnderAPermutation) {
  Matrix A = Matrix::Zero(6, 6);
  A(0, 3) = 1.0;
  A(4, 1) = 2.0;
  A(5, 4) = 3.0;
  A(2, 2) = -1.0;
  using Groups = std::vector<std::vector<Index>>;
  EXPECT_EQ(coupled_groups(A), (Groups{{2}, {0, 3}, {1, 4, 5}}));
  EXPECT_TRUE(coupled_groups(Matrix(0, 0)).empty());
  EXPECT_THROW(coupled_groups(Matrix::Zero(2, 3)), InvalidArgument);
}

}  // namespace
}  // namespace quell
