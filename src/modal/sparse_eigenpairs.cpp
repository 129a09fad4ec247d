// Lowest eigenpairs of K z = λ M z by implicitly restarted Lanczos in shift-invert mode
// (Ericsson and Ruhe 1980, Math. Comp. 35), symmetrized with the Cholesky factor of the shifted
// matrix: with P(K − σM)Pᵀ = LLᵀ and w = LᵀP z, K z = λ M z becomes the standard symmetric
// problem L⁻¹ P M Pᵀ L⁻ᵀ w = ν w, ν = 1/(λ − σ) (Grimes, Lewis and Simon 1994, SIAM J. Matrix
// Anal. Appl. 15, §3), so Lanczos (Spectra's SymEigsSolver) needs no M-inner products. σ < 0
// makes K − σM positive definite when there are rigid modes. CHOLMOD's sparse Cholesky
// factorization (modal/cholmod_factor.hpp: AMD or METIS ordering, supernodal or simplicial)
// provides L and P.
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>

#include "modal/cholmod_factor.hpp"
#include "modal/eigen_solvers.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

// The factor of K − σM; its failure names the shifted matrix.
CholmodFactor shifted_factor(const Eigen::SparseMatrix<double>& K,
                             const Eigen::SparseMatrix<double>& M, double sigma) {
  try {
    return CholmodFactor(K - sigma * M);
  } catch (const NumericalError& e) {
    throw NumericalError(
        fmt::format("modal analysis: K - ({})*M is not factorizable (is M positive definite?): {}",
                    sigma, e.what()));
  }
}

// y = L⁻¹ P M Pᵀ L⁻ᵀ x, the operator of the symmetrized shift-invert problem.
class ShiftInvertOperator {
 public:
  using Scalar = double;

  ShiftInvertOperator(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                      double sigma)
      : M_(M), llt_(shifted_factor(K, M, sigma)), u_(M.rows()), v_(M.rows()) {}

  Eigen::Index rows() const { return M_.rows(); }
  Eigen::Index cols() const { return M_.cols(); }

  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    const Eigen::VectorXi& p = llt_.permutation();
    y = Eigen::Map<const Eigen::VectorXd>(x_in, rows());
    llt_.solve_Lt(y);
    u_(p) = y;  // u = Pᵀ L⁻ᵀ x
    v_.noalias() = M_ * u_;
    y = v_(p);  // y = P M u
    llt_.solve_L(y);
  }

  // z = Pᵀ L⁻ᵀ w for each column w.
  Eigen::MatrixXd mode_shapes(Eigen::MatrixXd W) const {
    llt_.solve_Lt(W);
    Eigen::MatrixXd Z(W.rows(), W.cols());
    Z(llt_.permutation(), Eigen::all) = W;
    return Z;
  }

 private:
  const Eigen::SparseMatrix<double>& M_;
  CholmodFactor llt_;
  mutable Eigen::VectorXd u_, v_;  // workspaces: perform_op does not allocate
};

}  // namespace

EigenPairs sparse_eigenpairs(const Eigen::SparseMatrix<double>& K,
                             const Eigen::SparseMatrix<double>& M, Eigen::Index nev, double shift,
                             double tolerance, int max_iterations) {
  const Eigen::Index n = K.rows();
  require(nev >= 1 && nev < n, "sparse modal analysis: modes must be in [1, {}], got {}", n - 1,
          nev);
  require(shift < 0.0, "sparse modal analysis: the shift must be < 0, got {}", shift);
  ShiftInvertOperator op(K, M, shift);
  const Eigen::Index ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  Spectra::SymEigsSolver<ShiftInvertOperator> eigs(op, nev, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, max_iterations, tolerance,
               Spectra::SortRule::LargestAlge);
  // ν descending is λ = σ + 1/ν ascending.
  const Eigen::VectorXd nu = eigs.eigenvalues();
  EigenPairs out{(1.0 / nu.array() + shift).matrix(), op.mode_shapes(eigs.eigenvectors()),
                 eigs.info() == Spectra::CompInfo::Successful};
  for (Eigen::Index k = 0; k < out.Z.cols(); ++k)
    out.Z.col(k) /= std::sqrt(out.Z.col(k).dot(M * out.Z.col(k)));
  return out;
}

}  // namespace quell
