// Modal analysis of an FE model: the generalized symmetric eigenproblem K z = ω² M z, the
// lowest modes mass-normalized (ZᵀMZ = I), rigid-body modes reported with ω = 0 exactly and an
// M-orthonormal rigid basis.
//
//   const FeModel fe = fem::assemble(fem::read_structure("examples/two_link/structure.yaml"));
//   const ModalSolution s = modal_analysis(fe, {.modes = 8});
//   s.omega            // rad/s, ascending; s.omega.head(s.rigid_modes) are 0
//   const ModalModel m = modal_model(s, fe.dofs, {"tip:uy", "joint1:rz"});
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/modal/modal_model.hpp"

namespace quell {

enum class EigenMethod {
  automatic,  // dense up to dense_limit DOFs, sparse beyond
  dense,      // Eigen's GeneralizedSelfAdjointEigenSolver (LAPACK-style QR), all modes
  sparse,     // Lanczos (Spectra) on the shift-invert operator about `shift`, symmetrized with the
              // sparse Cholesky factor of K − σM (SuiteSparse CHOLMOD: AMD or METIS ordering,
              // supernodal for dense factors, simplicial LLᵀ for frames)
};

struct ModalOptions {
  Eigen::Index modes = 0;  // how many of the lowest modes (rigid included); 0 = all (dense)
  EigenMethod method = EigenMethod::automatic;
  Eigen::Index dense_limit = 1500;  // automatic: dense at or below this many DOFs
  double shift = -1.0;              // sparse: σ [rad²/s²] < 0, so K − σM is positive definite
  double tolerance = 1e-10;         // sparse: Spectra's relative convergence tolerance
  int max_iterations = 1000;        // sparse: restarts
  // Eigenvalues below 100·ε·max(Kii/Mii) count as rigid-body modes (raw K, M whose rigid motions
  // are not given). modal_analysis(FeModel) turns this off: the structure's kinematics give them.
  bool numeric_rigid_modes = true;
};

struct ModalSolution {
  Eigen::VectorXd omega;  // natural frequencies [rad/s], ascending, rigid ones exactly 0
  Eigen::MatrixXd Z;      // n × modes, mass-normalized mode shapes
  Eigen::Index rigid_modes = 0;
  double orthonormality_error = 0.0;  // max |ZᵀMZ − I|, checked ≤ 1e-8
  bool converged = true;              // sparse: Spectra converged on all requested modes
};

// Solves K z = ω² M z for K (n × n, symmetric positive semidefinite) and M (n × n, symmetric
// positive definite). `rigid_basis` (n × r) spans the known rigid-body motions (K·R = 0): they are
// returned as the first r modes, M-orthonormalized, with ω = 0, and the flexible modes are
// computed M-orthogonal to them. With an empty basis, eigenvalues below 100·ε·max(Kii/Mii) (the
// rounding level of a backward-stable solver) are identified as rigid numerically.
// Throws InvalidArgument for mismatched sizes or options (modes > n, sparse without modes),
// NumericalError if M is not positive definite, K·R ≠ 0, a flexible eigenvalue is numerically
// zero (a mechanism the basis misses), or ZᵀMZ deviates from I by more than 1e-8.
ModalSolution modal_analysis(const Eigen::SparseMatrix<double>& K,
                             const Eigen::SparseMatrix<double>& M,
                             const Eigen::MatrixXd& rigid_basis, const ModalOptions& options);
// The same for an assembled structure, with its kinematic rigid-body motions (and no numerical
// rigid-mode detection: see ModalOptions::numeric_rigid_modes).
ModalSolution modal_analysis(const fem::FeModel& fe, const ModalOptions& options);

// The mode rows of `solution` at the named DOFs (addresses as fem::DofMap::functional).
ModalModel modal_model(const ModalSolution& solution, const fem::DofMap& dofs,
                       const std::vector<std::string>& dof_names);

}  // namespace quell
