// Sparse Cholesky factorization by SuiteSparse CHOLMOD (Chen, Davis, Hager and Rajamanickam
// 2008, ACM TOMS 35(3) 22): cholmod_analyze (ordering, symbolic analysis, supernodal or
// simplicial), cholmod_factorize (numeric LLᵀ), cholmod_solve2 (triangular solves with reused
// workspaces). A is passed to CHOLMOD as a view of Eigen's compressed column storage (no copy).
#include "modal/cholmod_factor.hpp"

#include <cholmod.h>

#include <string>

#include "quell/base/error.hpp"

namespace quell {

namespace {

// Supernodal when flops/nnz(L) ≥ this, simplicial LLᵀ below (CHOLMOD's default switch is 40).
// Measured here (2 cores, OpenBLAS), factorization + 50 solve pairs: the 1e6-DOF lattice frame
// (flops/nnz(L) = 55) takes 2.4 s + 2.3 s simplicial against 5.1 s + 5.8 s supernodal, the
// 1e6-DOF grillage (16) 3.1 s + 3.0 s against 11.8 s + 14.4 s; a 30³ grid Laplacian (630) takes
// 5.0 s + 0.9 s simplicial against 1.1 s + 0.8 s supernodal, a 20³ one (370) is even.
constexpr double kSupernodalSwitch = 400.0;

}  // namespace

struct CholmodFactor::Common {
  cholmod_common c;
  Common() {
    cholmod_start(&c);
    c.print = 0;     // quell reports the failure itself: CHOLMOD must not write to stderr
    c.final_ll = 1;  // a simplicial factor stays LLᵀ (not LDLᵀ), as the callers need L
    c.supernodal_switch = kSupernodalSwitch;
  }
  ~Common() { cholmod_finish(&c); }
  Common(const Common&) = delete;
  Common& operator=(const Common&) = delete;
};

void CholmodFactor::FactorDeleter::operator()(cholmod_factor* factor) const {
  cholmod_free_factor(&factor, common);
}

void CholmodFactor::DenseDeleter::operator()(cholmod_dense* dense) const {
  cholmod_free_dense(&dense, common);
}

namespace {

std::string status_text(int status) {
  switch (status) {
    case CHOLMOD_OUT_OF_MEMORY:
      return "out of memory";
    case CHOLMOD_TOO_LARGE:
      return "the factor is too large for 32-bit indices";
    case CHOLMOD_INVALID:
      return "invalid input";
    case CHOLMOD_NOT_INSTALLED:
      return "method not installed";
    default:
      return fmt::format("status {}", status);
  }
}

// Throws unless the last CHOLMOD call succeeded (warnings other than "not positive definite",
// such as a tiny diagonal of L, are left to the caller's residual checks).
void check(const cholmod_common& c, bool ok, const char* routine) {
  require<NumericalError>(ok && c.status >= CHOLMOD_OK, "sparse Cholesky: {} failed: {}", routine,
                          status_text(c.status));
}

// CHOLMOD's view of the lower triangle of A (stype −1: the strict upper part is ignored).
cholmod_sparse lower_view(const Eigen::SparseMatrix<double>& A) {
  cholmod_sparse s{};
  s.nrow = s.ncol = static_cast<size_t>(A.rows());
  s.nzmax = static_cast<size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());  // CHOLMOD does not write to a matrix it analyzes
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.x = const_cast<double*>(A.valuePtr());
  s.stype = -1;
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

}  // namespace

CholmodFactor::CholmodFactor(const Eigen::SparseMatrix<double>& A)
    : common_(std::make_unique<Common>()),
      factor_(nullptr, {&common_->c}),
      x_(nullptr, {&common_->c}),
      y_(nullptr, {&common_->c}),
      e_(nullptr, {&common_->c}),
      n_(A.rows()) {
  require(A.rows() == A.cols(), "sparse Cholesky: the matrix must be square, got {}x{}", A.rows(),
          A.cols());
  require(A.isCompressed(), "sparse Cholesky: the matrix (n = {}) must be in compressed storage",
          n_);
  require(A.coeffs().allFinite(), "sparse Cholesky: the matrix (n = {}) has a non-finite entry",
          n_);
  cholmod_common& c = common_->c;
  cholmod_sparse a = lower_view(A);
  factor_.reset(cholmod_analyze(&a, &c));
  check(c, factor_ != nullptr, "cholmod_analyze");
  const bool ok = cholmod_factorize(&a, factor_.get(), &c);
  if (c.status == CHOLMOD_NOT_POSDEF)
    throw NumericalError(fmt::format(
        "sparse Cholesky: the matrix (n = {}) is not positive definite: the pivot of row/column "
        "{} (column {} after the fill-reducing permutation) is not positive",
        n_, static_cast<const int*>(factor_->Perm)[factor_->minor], factor_->minor));
  check(c, ok, "cholmod_factorize");
  perm_ = Eigen::Map<const Eigen::VectorXi>(static_cast<const int*>(factor_->Perm), n_);
}

CholmodFactor::~CholmodFactor() = default;

void CholmodFactor::solve(int system, Eigen::Ref<Eigen::MatrixXd> X) const {
  require(X.rows() == n_, "sparse Cholesky solve: the right-hand side must have {} rows, got {}",
          n_, X.rows());
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(n_);
  b.ncol = static_cast<size_t>(X.cols());
  b.d = static_cast<size_t>(X.outerStride());
  b.nzmax = b.d * b.ncol;
  b.x = X.data();
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = x_.release();
  cholmod_dense* y = y_.release();
  cholmod_dense* e = e_.release();
  const bool ok =
      cholmod_solve2(system, factor_.get(), &b, nullptr, &x, nullptr, &y, &e, &common_->c);
  x_.reset(x);
  y_.reset(y);
  e_.reset(e);
  check(common_->c, ok, "cholmod_solve2");
  X = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>(
      static_cast<const double*>(x->x), n_, X.cols(), Eigen::OuterStride<>(x->d));
}

bool CholmodFactor::supernodal() const { return factor_->is_super != 0; }

void CholmodFactor::solve_L(Eigen::Ref<Eigen::MatrixXd> X) const { solve(CHOLMOD_L, X); }

void CholmodFactor::solve_Lt(Eigen::Ref<Eigen::MatrixXd> X) const { solve(CHOLMOD_Lt, X); }

Eigen::SparseMatrix<double> CholmodFactor::matrix_L() const {
  cholmod_common& c = common_->c;
  std::unique_ptr<cholmod_factor, FactorDeleter> copy(cholmod_copy_factor(factor_.get(), &c), {&c});
  check(c, copy != nullptr, "cholmod_copy_factor");
  cholmod_sparse* s = cholmod_factor_to_sparse(copy.get(), &c);
  check(c, s != nullptr, "cholmod_factor_to_sparse");
  const Eigen::SparseMatrix<double> L = Eigen::Map<const Eigen::SparseMatrix<double>>(
      n_, n_, static_cast<const int*>(s->p)[n_], static_cast<const int*>(s->p),
      static_cast<const int*>(s->i), static_cast<const double*>(s->x));
  cholmod_free_sparse(&s, &c);
  return L;
}

}  // namespace quell
