// Lyapunov (A X + X Aᵀ + F Fᵀ = 0) and Stein (A X Aᵀ − X + F Fᵀ = 0) equations of a block-diagonal
// A, after Bartels & Stewart ("Solution of the matrix equation AX + XB = C", Comm. ACM 15, 1972),
// whose back substitution on a quasi-triangular A reduces here to independent blocks: with A =
// blkdiag(Aᵢ), block (i, j) of X solves the Sylvester equation Aᵢ Xᵢⱼ + Xᵢⱼ Aⱼᵀ = −(F Fᵀ)ᵢⱼ
// (Stein: Aᵢ Xᵢⱼ Aⱼᵀ − Xᵢⱼ = −(F Fᵀ)ᵢⱼ). O(n²·k) for F n×k.
//
// Closed form (Bartels–Stewart with diagonalized blocks: Golub & Van Loan, Matrix Computations,
// 4th ed., §7.6.3; Antoulas, Approximation of Large-Scale Dynamical Systems, 2005, §6.1). A 2×2
// block with complex eigenvalues λ, λ̄ is Aᵢ = Vᵢ Λᵢ Vᵢ⁻¹ with Vᵢ = [wᵢ w̄ᵢ], wᵢ = [1; ηᵢ]
// (computed once per block; ηᵢ = λᵢ for a modal block), and Yᵢ = Vᵢ⁻¹Fᵢ has the rows yᵢ, ȳᵢ (F
// real). Then Xᵢⱼ = Vᵢ Z Vⱼᵀ with Z_kl = −(Yᵢ Yⱼᵀ)_kl / (λᵢₖ + λⱼₗ) (Stein: / (λᵢₖ λⱼₗ − 1)); X is
// real, so Z has conjugate symmetry and Xᵢⱼ = 2 Re(wᵢ (Z₁₁ wⱼᵀ + Z₁₂ wⱼᴴ)) with
// Z₁₁ = −yᵢ·yⱼ / (λᵢ + λⱼ) and Z₁₂ = −yᵢ·ȳⱼ / (λᵢ + λ̄ⱼ): two complex products and quotients per
// pair. The damping must survive in the denominators λᵢ + λ̄ⱼ = (Re λᵢ + Re λⱼ) + j(Im λᵢ − Im λⱼ),
// whose real part (−ζ(ωᵢ + ωⱼ), tiny against ω) is formed from the traces (Re λ = trace/2 exactly
// to rounding) and whose imaginary part from Im λ = √(det − (trace/2)²) (no cancellation at small
// ζ); the Stein denominators are rewritten as λᵢλ̄ⱼ − 1 = (λᵢ − λⱼ)λ̄ⱼ + (det Aⱼ − 1) for the same
// reason.
//
// Kronecker fallback. Blocks without a well-conditioned complex eigendecomposition (1×1 blocks,
// 2×2 blocks with real eigenvalues such as overdamped or rigid modes, near-defective blocks) are
// solved pair by pair as a Kronecker system of order ≤ 4 (Golub & Van Loan §7.6.3) in scaled
// coordinates: a modal block [0 1; −ω² −2ζω] is scaled by D = diag(1, ω) to [0 ω; −ω −2ζω] (in
// general D = diag(1, s), s = √|a₂₁/a₁₂|, equalizes the off-diagonal magnitudes); X̃ = D⁻¹XD⁻¹
// solves the equation with F̃ = D⁻¹F. Unscaled, the 4×4 system of a block with itself has
// condition ≈ ω/ζ (2e10 at ω = 1e6, ζ = 5e-5); scaled its eigenvalues are 2λ, 2λ̄ and −2ζω
// (twice), condition ≈ 1/ζ (2e4), so the solution is accurate to ~1e-12. LU with partial pivoting
// (fixed-size storage, no allocation per pair) and one step of iterative refinement. The same
// scaling makes the eigenvector matrix of a modal block well conditioned, κ(V) = √((1+ζ)/(1−ζ)).
//
// X is column-major and each entry written once: the pairs of the lower block triangle column by
// column (inner loop over the block rows), each block stored with its transpose (measured faster
// than mirroring the triangle afterwards). For k = 2 a pair costs ~12 ns (800 states: 1.2 ms);
// a first call also pays the page faults of the fresh n×n X.
#include "modal_lyapunov.hpp"

#include <Eigen/LU>
#include <cmath>
#include <optional>
#include <vector>

#include "quell/base/error.hpp"

namespace quell::detail {
namespace {

using Index = Eigen::Index;
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;

// Smallest pivot (closed form: denominator), relative to the largest (to the eigenvalue
// magnitudes), below which a pair's equation counts as singular (λᵢ + λⱼ = 0, e.g. two rigid
// modes, or two undamped modes of one frequency).
constexpr double kSingularPivot = 1e-14;

// Largest condition number κ(V) = ‖V‖‖V⁻¹‖ of a scaled block's eigenvector matrix V = [v v̄] for
// which the closed form is used. Its rounding error grows like κ(V)² ε (1e2 ε at the bound, within
// the Kronecker path's 1/ζ-conditioned accuracy); a modal block has κ(V) = √((1+ζ)/(1−ζ)), so the
// closed form takes ζ ≤ 0.98 and the Kronecker path the nearly critically damped rest.
constexpr double kMaxEigenvectorCondition = 10.0;

// One diagonal block in scaled coordinates: Ã = D⁻¹AᵢD, D = diag(1, scale).
struct ScaledBlock {
  Index start = 0;
  Index size = 1;
  double scale = 1.0;
  Small A;
};

ScaledBlock scaled_block(const Matrix& A, Index start, Index size, bool transpose) {
  ScaledBlock block{start, size, 1.0, A.block(start, start, size, size)};
  if (transpose) block.A.transposeInPlace();
  if (size == 2 && block.A(0, 1) != 0.0 && block.A(1, 0) != 0.0) {
    block.scale = std::sqrt(std::abs(block.A(1, 0) / block.A(0, 1)));
    block.A(0, 1) *= block.scale;
    block.A(1, 0) /= block.scale;
  }
  return block;
}

// The eigendecomposition of a 2×2 block with complex eigenvalues: λ = re + j·im (im > 0), |λ|,
// det − 1 (the Stein denominators), and the second entry η of its eigenvector [1; η] in the
// original (unscaled) coordinates.
struct ComplexModeBlock {
  double re = 0.0;
  double im = 0.0;
  double magnitude = 0.0;
  double det_minus_one = 0.0;
  Complex w;
};

// The closed-form data of a scaled block [a b; c d], or nothing when the block is 1×1, has real
// eigenvalues, or has κ(V) > kMaxEigenvectorCondition.
std::optional<ComplexModeBlock> complex_mode_block(const ScaledBlock& block) {
  if (block.size != 2) return std::nullopt;
  const double a = block.A(0, 0), b = block.A(0, 1), c = block.A(1, 0), d = block.A(1, 1);
  const double half_difference = 0.5 * (d - a);
  const double im_squared = -b * c - half_difference * half_difference;
  if (!(im_squared > 0.0)) return std::nullopt;
  const double im = std::sqrt(im_squared);
  // Eigenvector [1; v] of λ: (λ − a)/b with λ − a = (d − a)/2 + j·im, in scaled coordinates.
  const Complex v(half_difference / b, im / b);
  // The singular values of V = [[1; v] [1; v̄]] are √(|u|² ± |uᵀu|) for u = [1; v], so
  // κ(V) ≤ K ⟺ |uᵀu| ≤ |u|² (K² − 1)/(K² + 1).
  constexpr double K2 = kMaxEigenvectorCondition * kMaxEigenvectorCondition;
  if (std::abs(1.0 + v * v) > (1.0 + std::norm(v)) * (K2 - 1.0) / (K2 + 1.0)) return std::nullopt;
  const double re = 0.5 * (a + d);
  return ComplexModeBlock{re, im, std::sqrt(re * re + im * im), std::fma(a, d, -1.0) - b * c,
                          block.scale * v};
}

void require_regular(bool regular, Index start_i, Index start_j) {
  require<NumericalError>(regular,
                          "modal Lyapunov equation: blocks at states {} and {} of A have "
                          "eigenvalues that make the equation singular",
                          start_i + 1, start_j + 1);
}

// The Kronecker matrix of X ↦ Aᵢ X + X Aⱼᵀ (discrete X ↦ Aᵢ X Aⱼᵀ − X) on vec(X), column-major,
// for p×p Aᵢ and q×q Aⱼ (fixed sizes: this runs for every pair of blocks).
template <int p, int q>
Eigen::Matrix<double, p * q, p * q> kronecker_operator(const Small& Ai, const Small& Aj,
                                                       bool discrete) {
  using Operator = Eigen::Matrix<double, p * q, p * q>;
  const Eigen::Matrix<double, p, p> ai = Ai;
  Operator M = Operator::Zero();
  for (int l = 0; l < q; ++l)
    for (int k = 0; k < q; ++k) {
      if (discrete)
        M.template block<p, p>(l * p, k * p) = Aj(l, k) * ai;
      else
        M.template block<p, p>(l * p, k * p).diagonal().setConstant(Aj(l, k));
    }
  if (discrete)
    M -= Operator::Identity();
  else
    for (int l = 0; l < q; ++l) M.template block<p, p>(l * p, l * p) += ai;
  return M;
}

// Whether the LU factors' pivots are all above kSingularPivot relative to the largest one (the
// cheap singularity test: a rigid mode paired with itself gives a zero pivot).
template <class Factors>
bool pivots_regular(const Factors& lu) {
  const auto pivots = lu.diagonal().cwiseAbs();
  return pivots.minCoeff() > kSingularPivot * pivots.maxCoeff();
}

// X̃ᵢⱼ (p×q) of the scaled equation with right-hand side Q̃ᵢⱼ.
template <int p, int q>
Eigen::Matrix<double, p, q> solve_pair(const ScaledBlock& bi, const ScaledBlock& bj,
                                       const Eigen::Matrix<double, p, q>& Q, bool discrete) {
  using Rhs = Eigen::Matrix<double, p * q, 1>;
  const auto M = kronecker_operator<p, q>(bi.A, bj.A, discrete);
  const Rhs rhs = -Q.reshaped();
  const Eigen::PartialPivLU<Eigen::Matrix<double, p * q, p * q>> lu(M);
  require_regular(pivots_regular(lu.matrixLU()), bi.start, bj.start);
  Rhs x = lu.solve(rhs);
  x += lu.solve(Rhs(rhs - M * x));
  return x.reshaped(p, q);
}

// Block (i, j) of X from the scaled rows F̃ᵢ, F̃ⱼ, back in the original coordinates, in fixed-size
// storage.
template <int p, int q, class Rows>
void store_kronecker_pair(const ScaledBlock& bi, const ScaledBlock& bj, const Rows& F,
                          bool discrete, Matrix& X) {
  const Eigen::Matrix<double, p, q> Q =
      F.middleRows(bi.start, p).lazyProduct(F.middleRows(bj.start, q).transpose());
  Eigen::Matrix<double, p, q> Xij = solve_pair<p, q>(bi, bj, Q, discrete);
  if constexpr (p == q)
    if (bi.start == bj.start) Xij = (0.5 * (Xij + Xij.transpose())).eval();
  if constexpr (p == 2) Xij.row(1) *= bi.scale;
  if constexpr (q == 2) Xij.col(1) *= bj.scale;
  X.block<p, q>(bi.start, bj.start) = Xij;
  X.block<q, p>(bj.start, bi.start) = Xij.transpose();
}

template <class Rows>
void store_kronecker_pair(const ScaledBlock& bi, const ScaledBlock& bj, const Rows& F,
                          bool discrete, Matrix& X) {
  if (bi.size == 2 && bj.size == 2) return store_kronecker_pair<2, 2>(bi, bj, F, discrete, X);
  if (bi.size == 2) return store_kronecker_pair<2, 1>(bi, bj, F, discrete, X);
  if (bj.size == 2) return store_kronecker_pair<1, 2>(bi, bj, F, discrete, X);
  store_kronecker_pair<1, 1>(bi, bj, F, discrete, X);
}

// The rows y = [Re y; Im y] (2k) of Y = V⁻¹Fᵢ for the block's rows F₀, F₁ of F: with V = [[1; η]
// [1; η̄]], y = (η̄F₀ − F₁)/(η̄ − η) = F₀/2 + j(Re η F₀ − F₁)/(2 Im η).
void fill_mode_rows(const ComplexModeBlock& block, const Matrix& F, Index start, double* y) {
  const Index k = F.cols();
  for (Index m = 0; m < k; ++m) {
    y[m] = 0.5 * F(start, m);
    y[k + m] = (block.w.real() * F(start, m) - F(start + 1, m)) / (2.0 * block.w.imag());
  }
}

// The products yᵢ·yⱼ and yᵢ·ȳⱼ of two blocks' rows (layout of mode_rows).
struct RowProducts {
  Complex same;
  Complex conjugate;
};

RowProducts row_products(const double* yi, const double* yj, Index k) {
  double rr = 0.0, ii = 0.0, ri = 0.0, ir = 0.0;
  for (Index m = 0; m < k; ++m) {
    rr += yi[m] * yj[m];
    ii += yi[k + m] * yj[k + m];
    ri += yi[m] * yj[k + m];
    ir += yi[k + m] * yj[m];
  }
  return {Complex(rr - ii, ri + ir), Complex(rr + ii, ir - ri)};
}

// λᵢ + λⱼ and λᵢ + λ̄ⱼ (discrete: λᵢλⱼ − 1 = (λᵢ − λ̄ⱼ)λⱼ + (det Aⱼ − 1) and
// λᵢλ̄ⱼ − 1 = (λᵢ − λⱼ)λ̄ⱼ + (det Aⱼ − 1)), with the scale against which they count as zero.
struct Denominators {
  Complex same;
  Complex conjugate;
  double scale;
};

// a·b for finite a and b, without the NaN-recovery branch (C99 Annex G) of std::complex's
// operator*; this runs several times for every pair of blocks.
Complex product(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// Re(a·b).
double real_product(Complex a, Complex b) { return a.real() * b.real() - a.imag() * b.imag(); }

Denominators denominators(const ComplexModeBlock& bi, const ComplexModeBlock& bj, bool discrete) {
  if (!discrete) {
    const double re = bi.re + bj.re;
    return {Complex(re, bi.im + bj.im), Complex(re, bi.im - bj.im), bi.magnitude + bj.magnitude};
  }
  const double re = bi.re - bj.re;
  const Complex lambda_j(bj.re, bj.im);
  return {product(Complex(re, bi.im + bj.im), lambda_j) + bj.det_minus_one,
          product(Complex(re, bi.im - bj.im), std::conj(lambda_j)) + bj.det_minus_one,
          bi.magnitude * bj.magnitude + 1.0};
}

// −z/d, by z·d̄/|d|² (d is checked to be well away from 0 and from overflow).
Complex negative_quotient(Complex z, Complex d) {
  const double scale = -1.0 / std::norm(d);
  const Complex numerator = product(z, std::conj(d));
  return {scale * numerator.real(), scale * numerator.imag()};
}

// Xᵢⱼ = 2 Re(wᵢ (Z₁₁ wⱼᵀ + Z₁₂ wⱼᴴ)), wᵢ = [1; ηᵢ], from the rows of both blocks, written
// entry by entry at (row, col) and transposed at (col, row) (a 2×2 temporary would be stored and
// reloaded); a diagonal pair (row = col) is made exactly symmetric.
void store_closed_form(const ComplexModeBlock& bi, const ComplexModeBlock& bj, const RowProducts& y,
                       const Denominators& d, Index row, Index col, Matrix& X) {
  const Complex z11 = negative_quotient(y.same, d.same);
  const Complex z12 = negative_quotient(y.conjugate, d.conjugate);
  const Complex u0 = z11 + z12;
  const Complex u1 = product(z11, bj.w) + product(z12, std::conj(bj.w));
  const double x00 = 2.0 * u0.real(), x11 = 2.0 * real_product(bi.w, u1);
  double x10 = 2.0 * real_product(bi.w, u0), x01 = 2.0 * u1.real();
  if (row == col) x10 = x01 = 0.5 * (x10 + x01);
  X(row, col) = x00;
  X(row + 1, col) = x10;
  X(row, col + 1) = x01;
  X(row + 1, col + 1) = x11;
  X(col, row) = x00;
  X(col, row + 1) = x10;
  X(col + 1, row) = x01;
  X(col + 1, row + 1) = x11;
}

bool denominators_regular(const Denominators& d) {
  const double floor = kSingularPivot * d.scale;
  return std::norm(d.same) > floor * floor && std::norm(d.conjugate) > floor * floor &&
         std::isfinite(std::norm(d.same)) && std::isfinite(std::norm(d.conjugate));
}

// Blocks of the closed form, each with its rows of Y (one column of `rows`).
struct ModeRows {
  std::vector<std::optional<ComplexModeBlock>> blocks;
  Matrix rows;
};

ModeRows mode_rows(const std::vector<ScaledBlock>& scaled, const Matrix& F) {
  ModeRows modes{{}, Matrix::Zero(2 * F.cols(), Index(scaled.size()))};
  modes.blocks.reserve(scaled.size());
  for (std::size_t b = 0; b < scaled.size(); ++b) {
    modes.blocks.push_back(complex_mode_block(scaled[b]));
    if (modes.blocks.back())
      fill_mode_rows(*modes.blocks.back(), F, scaled[b].start, modes.rows.col(Index(b)).data());
  }
  return modes;
}

void store_closed_form_pair(const ModeRows& modes, std::size_t i, std::size_t j, Index start_i,
                            Index start_j, bool discrete, Matrix& X) {
  const ComplexModeBlock& bi = *modes.blocks[i];
  const ComplexModeBlock& bj = *modes.blocks[j];
  const Denominators d = denominators(bi, bj, discrete);
  require_regular(denominators_regular(d), start_i, start_j);
  const Index k = modes.rows.rows() / 2;
  const RowProducts y =
      row_products(modes.rows.col(Index(i)).data(), modes.rows.col(Index(j)).data(), k);
  store_closed_form(bi, bj, y, d, start_i, start_j, X);
}

}  // namespace

Matrix modal_lyapunov(const Matrix& A, const std::vector<Index>& blocks, const Matrix& F,
                      bool discrete, bool transpose) {
  std::vector<ScaledBlock> scaled;
  scaled.reserve(blocks.size());
  Index start = 0;
  for (const Index size : blocks) {
    scaled.push_back(scaled_block(A, start, size, transpose));
    start += size;
  }
  const ModeRows modes = mode_rows(scaled, F);
  // F̃ = D⁻¹F, row-major: Q̃ᵢⱼ = F̃ᵢ F̃ⱼᵀ is formed per Kronecker pair from contiguous rows.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> F_scaled = F;
  for (const ScaledBlock& b : scaled)
    if (b.size == 2) F_scaled.row(b.start + 1) /= b.scale;
  Matrix X(A.rows(), A.rows());
  for (std::size_t j = 0; j < scaled.size(); ++j)
    for (std::size_t i = j; i < scaled.size(); ++i) {
      if (modes.blocks[i] && modes.blocks[j])
        store_closed_form_pair(modes, i, j, scaled[i].start, scaled[j].start, discrete, X);
      else
        store_kronecker_pair(scaled[i], scaled[j], F_scaled, discrete, X);
    }
  return X;
}

}  // namespace quell::detail
