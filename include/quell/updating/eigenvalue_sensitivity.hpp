// Eigenvalue and natural-frequency sensitivities to structure parameters (Fox and Kapoor, "Rates
// of change of eigenvalues and eigenvectors", AIAA Journal 6(12), 1968): for the generalized
// problem K φᵢ = λᵢ M φᵢ with mass-normalized φᵢ (φᵢᵀMφᵢ = 1) and a simple eigenvalue λᵢ,
//
//   dλᵢ/dp = φᵢᵀ (∂K/∂p − λᵢ ∂M/∂p) φᵢ,    dfᵢ/dp = (dλᵢ/dp) / (4π ωᵢ)   (fᵢ = ωᵢ/2π = √λᵢ/2π).
//
//   const Structure s = read_structure("beam.yaml");
//   const ModalSolution modes = modal_analysis(assemble(s), {.modes = 6});
//   const auto p = parse_structure_parameter(s, "materials.steel.E");
//   const ModeSensitivities d = mode_sensitivities(s, modes, {0, 1, 2}, {&p, 1});
//   d.frequency(0, 0)   // ∂f₁/∂E [Hz/Pa]
#pragma once

#include <Eigen/SparseCore>
#include <span>
#include <vector>

#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure_parameter.hpp"
#include "quell/linalg/types.hpp"
#include "quell/modal/modal_analysis.hpp"

namespace quell {

// ∂K/∂p and ∂M/∂p of the assembled structure (n × n over its free DOFs).
struct SystemMatrixDerivative {
  Eigen::SparseMatrix<double> K;
  Eigen::SparseMatrix<double> M;
};

// The derivative of K and M in parameter p at s's value, from two assemblies a step h apart:
// central, (A(p + h) − A(p − h))/2h, unless p − h is inadmissible (then forward,
// (A(p + h) − A(p))/h). K and M are affine in p (fem::is_affine: every parameter except those
// of Timoshenko links), so either difference is exact up to rounding (≈ ε·‖A‖/(h·‖∂A/∂p‖));
// for a Timoshenko link's parameter the central one is accurate to O(h²). h = step, or, when
// step is 0, |p|/2 for an affine parameter (the rounding is smallest for a large step) and
// 1e-3·|p| for another.
// Throws InvalidArgument when step < 0, step is 0 and p is 0 (no scale to take a step of), or p
// is a joint stiffness of 0 (a free hinge: a stiffness would change the number of rigid-body
// modes); what assemble throws.
SystemMatrixDerivative system_matrix_derivative(const fem::Structure& s,
                                                const fem::StructureParameter& p,
                                                double step = 0.0);

struct ModeSensitivities {
  Matrix eigenvalue;  // modes × parameters: dλᵢ/dpⱼ [rad²/s² per unit of pⱼ]
  Matrix frequency;   // modes × parameters: dfᵢ/dpⱼ [Hz per unit of pⱼ]
};

// Sensitivities of the modes `modes` (indices into solution's columns, flexible: ω > 0) of the
// structure s, whose assembly gave `solution` (mass-normalized Z, n rows), to the parameters
// (steps as system_matrix_derivative, one per parameter or empty for the default). The formula
// needs simple eigenvalues: for a repeated one the result is the Rayleigh quotient of the given
// vector, not a derivative. Cost: 2 assemblies and one sparse product n × modes per parameter.
// Throws InvalidArgument for a mode index outside the solution or of a rigid mode, Z's rows ≠
// the DOFs of s, steps of the wrong size; what system_matrix_derivative throws.
ModeSensitivities mode_sensitivities(const fem::Structure& s, const ModalSolution& solution,
                                     std::span<const int> modes,
                                     std::span<const fem::StructureParameter> parameters,
                                     std::span<const double> steps = {});

}  // namespace quell
