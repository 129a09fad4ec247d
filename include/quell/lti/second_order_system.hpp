// SecondOrderSystem: M q̈ + C q̇ + K q = F u,  y = Cd q + Cv q̇ + Ca q̈ (+ base motion) — a
// structural plant before it becomes a state-space model: over the free DOFs of an FE model (the
// "FEA transient" reference of thesis sections 3.8–3.11, integrated by Newmark), or over modal
// coordinates (M = I, C = diag(2ζω), K = diag(ω²): ANSYS's mode-superposition transient).
// Builders: quell/modal/second_order_model.hpp.
//
// Base excitation: q is the motion relative to the base; a base-acceleration input u_j enters as
// the inertial load F(:, j) = −M r_j (r_j the rigid translation of the structure in the base's
// direction; modal: −Γ_j, the participation factors). An absolute output adds the base motion:
// y += base_displacement(:, j)·x_bj + base_velocity(:, j)·v_bj + base_acceleration(:, j)·u_j,
// with x_bj, v_bj the double and single time integral of u_j (zero initial base motion). The
// three base maps are zero for every other input.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

namespace quell {

struct SecondOrderSystem {
  Eigen::SparseMatrix<double> M, C, K;  // n × n; M symmetric positive definite
  Eigen::MatrixXd F;                    // n × m: generalized force of each input
  Eigen::MatrixXd Cd, Cv, Ca;           // p × n: output maps on q, q̇, q̈
  Eigen::MatrixXd base_displacement, base_velocity, base_acceleration;  // p × m
  std::vector<std::string> input_names, output_names;                   // m, p

  Eigen::Index n() const { return M.rows(); }
  Eigen::Index nu() const { return F.cols(); }
  Eigen::Index ny() const { return Cd.rows(); }
};

// Throws InvalidArgument naming the member whose size disagrees with n, m, p (taken from M, F
// and Cd) or that holds a non-finite entry.
void check(const SecondOrderSystem& system);

}  // namespace quell
