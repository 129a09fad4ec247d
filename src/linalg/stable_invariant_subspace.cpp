// Blocked reordering of a real Schur form (D. Kressner, "Block algorithms for reordering standard
// and generalized Schur forms", ACM TOMS 32(4), 2006, §2): the eigenvalues with Re λ < 0 move up
// in chunks of at most kChunk through windows of kWindow rows. Inside a window LAPACK DTRSEN
// (adjacent swaps, Bai & Demmel, "On swapping diagonal blocks in real Schur form", Lin. Alg.
// Appl. 186, 1993) reorders it and accumulates the window's orthogonal factor W, which matrix
// products (DGEMM) then apply to the rest of T and to Z. DTRSEN on the whole matrix applies every
// rotation to whole rows and columns instead (level-1 work): on the 1600×1600 Hamiltonian of an
// 800-state modal model it takes 1.9 s, the blocked reordering 0.5 s, both backward stable.
// Every row of T is updated, so that the leading block T₁₁ (the stable eigenvalues) is the
// Schur form of M restricted to the subspace: M U = U T₁₁.
#include "stable_invariant_subspace.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "fortran.hpp"
#include "quell/base/error.hpp"

namespace quell::linalg_detail {
namespace {

using fortran::fint;
using Index = Eigen::Index;

// Chunks of half a window: a chunk sweep takes distance / (window − chunk) windows and there are
// m / chunk sweeps, fewest at chunk = window / 2. The window's size barely matters: at N = 1600,
// 64, 96 and 128 rows measured 0.38 to 0.44 s alike (fewer windows, but more swaps in each).
constexpr Index kWindow = 64;
constexpr Index kChunk = kWindow / 2;

// Whether rows k, k + 1 hold a 2×2 block (a complex pair).
bool starts_pair(const Matrix& T, Index k) { return k + 1 < T.rows() && T(k + 1, k) != 0.0; }

Index block_size(const Matrix& T, Index k) { return starts_pair(T, k) ? 2 : 1; }

// DGEES and DTRSEN standardize a 2×2 block to equal diagonal entries, the real part of its pair.
bool is_stable(const Matrix& T, Index k) { return T(k, k) < 0.0; }

// Buffers for one window, allocated once.
struct WindowWork {
  explicit WindowWork(Index n)
      : W(kWindow, kWindow),
        product(static_cast<std::size_t>(n * kWindow)),
        select(kWindow),
        wr(kWindow),
        wi(kWindow),
        work(kWindow) {}
  Matrix W;
  std::vector<double> product;  // an n×window or a window×n product
  std::vector<fortran::flogical> select;
  std::vector<double> wr, wi, work;
};

// product ← op(A) B (DGEMM; A, B column-major blocks, product rows×cols, at most its size),
// then the rows×cols block at target ← product.
void multiply_into(char transa, Index rows, Index cols, Index inner, const double* a, Index lda,
                   const double* b, Index ldb, std::vector<double>& product, double* target,
                   Index ldt) {
  const fint m = static_cast<fint>(rows), n = static_cast<fint>(cols);
  const fint k = static_cast<fint>(inner), la = static_cast<fint>(lda);
  const fint lb = static_cast<fint>(ldb), lp = std::max<fint>(1, m);
  const double one = 1.0, zero = 0.0;
  const char no = 'N';
  dgemm_(&transa, &no, &m, &n, &k, &one, a, &la, b, &lb, &zero, product.data(), &lp, 1, 1);
  Eigen::Map<Matrix, 0, Eigen::OuterStride<>>(target, rows, cols, Eigen::OuterStride<>(ldt)) =
      Eigen::Map<const Matrix>(product.data(), rows, cols);
}

// Moves the stable eigenvalues of the diagonal window T[lo, hi) to its top (DTRSEN, W ← the
// window's orthogonal factor), then T[0, lo) × [lo, hi) ← T·W, T[lo, hi) × [hi, N) ← WᵀT and
// Z[:, lo, hi) ← Z·W. Returns the number of stable eigenvalues in the window.
Index reorder_window(const char* routine, Matrix& T, Matrix& Z, Index lo, Index hi, WindowWork& w) {
  const Index size = hi - lo, n = T.rows();
  for (Index k = lo; k < hi; k += block_size(T, k)) {
    const bool stable = is_stable(T, k);
    for (Index j = k; j < k + block_size(T, k); ++j)
      w.select[static_cast<std::size_t>(j - lo)] = stable ? 1 : 0;
  }
  w.W.setIdentity(size, size);
  const fint order = static_cast<fint>(size), ldt = static_cast<fint>(n), liwork = 1;
  fint selected = 0, info = 0, iwork = 0;
  double unused_s = 0.0, unused_sep = 0.0;
  const char job = 'N', compq = 'V';
  fortran::clear_argument_error();
  dtrsen_(&job, &compq, w.select.data(), &order, &T(lo, lo), &ldt, w.W.data(), &order, w.wr.data(),
          w.wi.data(), &selected, &unused_s, &unused_sep, w.work.data(), &order, &iwork, &liwork,
          &info, 1, 1);
  info = fortran::check_argument_error("DTRSEN", info);
  require<NumericalError>(info == 0,
                          "{}: the real Schur form cannot be reordered: two eigenvalues near "
                          "rows {} to {} are too close to be swapped (DTRSEN info {})",
                          routine, lo, hi, info);
  if (lo > 0)
    multiply_into('N', lo, size, size, &T(0, lo), n, w.W.data(), size, w.product, &T(0, lo), n);
  if (hi < n)
    multiply_into('T', size, n - hi, size, w.W.data(), size, &T(lo, hi), n, w.product, &T(lo, hi),
                  n);
  multiply_into('N', n, size, size, &Z(0, lo), n, w.W.data(), size, w.product, &Z(0, lo), n);
  return selected;
}

}  // namespace

OrderedStableSchur ordered_stable_schur(const char* routine, Matrix T, Matrix Z) {
  const Index n = T.rows();
  WindowWork work(n);
  Index sorted = 0;  // T[0, sorted) holds only stable eigenvalues
  while (true) {
    while (sorted < n && is_stable(T, sorted)) sorted += block_size(T, sorted);
    // The chunk: the next stable eigenvalues, at most kChunk (one more for a pair); hi ends it.
    Index count = 0, hi = sorted;
    for (Index k = sorted; k < n && count < kChunk; k += block_size(T, k)) {
      if (!is_stable(T, k)) continue;
      count += block_size(T, k);
      hi = k + block_size(T, k);
    }
    if (count == 0) break;
    // Sweep the chunk up to `sorted`, one window at a time, each window overlapping the chunk.
    while (true) {
      Index lo = std::max(sorted, hi - kWindow);
      if (lo > sorted && T(lo, lo - 1) != 0.0) ++lo;  // a window never splits a pair
      const Index stable = reorder_window(routine, T, Z, lo, hi, work);
      if (lo == sorted) {
        require<NumericalError>(stable > 0,
                                "{}: an eigenvalue of the real Schur form crossed the imaginary "
                                "axis during the reordering (it lies numerically on the axis)",
                                routine);
        sorted += stable;
        break;
      }
      hi = lo + stable;
    }
  }
  for (Index k = 0; k < sorted; k += block_size(T, k))
    require<NumericalError>(is_stable(T, k),
                            "{}: the eigenvalue of the real Schur form at row {} crossed the "
                            "imaginary axis during the reordering (real part {:.3g}: numerically "
                            "on the axis)",
                            routine, k, T(k, k));
  return {Z.leftCols(sorted), T.topLeftCorner(sorted, sorted)};
}

Matrix stable_invariant_subspace(const char* routine, Matrix T, Matrix Z) {
  return ordered_stable_schur(routine, std::move(T), std::move(Z)).U;
}

}  // namespace quell::linalg_detail
