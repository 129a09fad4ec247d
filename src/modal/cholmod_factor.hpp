// Sparse Cholesky factorization P A Pᵀ = L Lᵀ by SuiteSparse CHOLMOD (Chen, Davis, Hager and
// Rajamanickam 2008, "Algorithm 887: CHOLMOD", ACM TOMS 35(3) 22). The fill-reducing P is
// CHOLMOD's default choice: AMD (Amestoy, Davis and Duff 1996), and METIS nested dissection
// (Karypis and Kumar 1998) when AMD's ordering is poor (flops/nnz(L) ≥ 500 and nnz(L)/nnz(A) ≥ 5)
// and METIS's is better; both are in Debian's build. The numeric factorization is supernodal
// (dense BLAS blocks) when the factor is dense enough to gain from it (flops/nnz(L) ≥ 400, e.g.
// 3D solids), simplicial LLᵀ otherwise (frames: chains of beam elements; measured in
// cholmod_factor.cpp). The triangular solves reuse CHOLMOD workspaces, so repeated solves do not
// allocate.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

struct cholmod_common_struct;
struct cholmod_factor_struct;
struct cholmod_dense_struct;

namespace quell {

class CholmodFactor {
 public:
  // Factorizes the symmetric positive definite A (n × n; only its lower triangle is read).
  // Throws InvalidArgument if A is not square or has a non-finite entry; NumericalError if A is
  // not positive definite (naming the failing column) or CHOLMOD fails (out of memory, too
  // large for 32-bit indices).
  explicit CholmodFactor(const Eigen::SparseMatrix<double>& A);
  ~CholmodFactor();
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;

  Eigen::Index rows() const { return n_; }
  bool supernodal() const;  // the factor's storage: supernodal or simplicial

  // X ← L⁻¹ X and X ← L⁻ᵀ X, X n × k in the permuted order. Allocates only when k changes.
  void solve_L(Eigen::Ref<Eigen::MatrixXd> X) const;
  void solve_Lt(Eigen::Ref<Eigen::MatrixXd> X) const;

  // The fill-reducing permutation as an index vector p: (P x)ₖ = x[p[k]], so
  // (P A Pᵀ)(k, l) = A(p[k], p[l]).
  const Eigen::VectorXi& permutation() const { return perm_; }

  // L as a sparse lower triangular matrix (a copy; for tests and diagnostics).
  Eigen::SparseMatrix<double> matrix_L() const;

 private:
  struct Common;  // RAII for cholmod_common: cholmod_start / cholmod_finish
  struct FactorDeleter {
    cholmod_common_struct* common;
    void operator()(cholmod_factor_struct* factor) const;
  };
  struct DenseDeleter {
    cholmod_common_struct* common;
    void operator()(cholmod_dense_struct* dense) const;
  };
  using DensePtr = std::unique_ptr<cholmod_dense_struct, DenseDeleter>;

  void solve(int system, Eigen::Ref<Eigen::MatrixXd> X) const;

  std::unique_ptr<Common> common_;  // declared first: destroyed after everything it allocated
  std::unique_ptr<cholmod_factor_struct, FactorDeleter> factor_;
  mutable DensePtr x_, y_, e_;  // cholmod_solve2's solution and workspaces, reused across calls
  Eigen::Index n_;
  Eigen::VectorXi perm_;
};

}  // namespace quell
