// Eigenvalue sensitivities to structure parameters (Fox and Kapoor, AIAA J. 6(12), 1968):
// dλᵢ/dp = φᵢᵀ(∂K/∂p − λᵢ ∂M/∂p)φᵢ with ∂K/∂p, ∂M/∂p from two assemblies.
#include "quell/updating/eigenvalue_sensitivity.hpp"

#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"

namespace quell {
namespace {

// The default steps relative to the parameter's value. For an affine parameter the difference is
// exact, so the step only sets the rounding: ε‖A‖/h of the matrices, amplified in φᵀ∂Aφ by the
// ratio of the largest to the mode's eigenvalue (10⁶ for the first mode of a 12-element beam)
// — hence a step of half the value. For a Timoshenko link's parameter 1e-3 balances the O(h²)
// truncation of the central difference (1e-6) against that rounding.
constexpr double kAffineRelativeStep = 0.5;
constexpr double kRelativeStep = 1e-3;

fem::FeModel assembled_at(fem::Structure s, const fem::StructureParameter& p, double value) {
  fem::set_parameter_value(s, p, value);
  return fem::assemble(s);
}

}  // namespace

SystemMatrixDerivative system_matrix_derivative(const fem::Structure& s,
                                                const fem::StructureParameter& p, double step) {
  const double value = fem::parameter_value(s, p);
  require(step >= 0.0 && std::isfinite(step), "parameter '{}': step must be >= 0, got {}", p.path,
          step);
  require(p.field != fem::ParameterField::joint_stiffness || value > 0.0,
          "parameter '{}': a joint stiffness of 0 is a free hinge (a mechanism); a stiffness "
          "would change the number of rigid-body modes: start from a value > 0 and declare "
          "mechanisms without the hinge",
          p.path);
  require(step > 0.0 || value != 0.0,
          "parameter '{}': the value is 0, so the step must be given (> 0)", p.path);
  const double relative = fem::is_affine(s, p) ? kAffineRelativeStep : kRelativeStep;
  const double h = step > 0.0 ? step : relative * std::abs(value);
  const bool central = value - h > 0.0 || (fem::may_be_zero(p.field) && value - h == 0.0);
  const fem::FeModel plus = assembled_at(s, p, value + h);
  const fem::FeModel base = central ? assembled_at(s, p, value - h) : assembled_at(s, p, value);
  const double width = central ? 2.0 * h : h;
  return {.K = (plus.K - base.K) / width, .M = (plus.M - base.M) / width};
}

ModeSensitivities mode_sensitivities(const fem::Structure& s, const ModalSolution& solution,
                                     std::span<const int> modes,
                                     std::span<const fem::StructureParameter> parameters,
                                     std::span<const double> steps) {
  require(steps.empty() || steps.size() == parameters.size(),
          "mode_sensitivities: {} steps for {} parameters (give one per parameter or none)",
          steps.size(), parameters.size());
  const Eigen::Index k = Eigen::Index(modes.size());
  Matrix Z(solution.Z.rows(), k);
  Vector lambda(k), omega(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const int mode = modes[std::size_t(i)];
    require(mode >= 0 && mode < solution.Z.cols(),
            "mode_sensitivities: mode index {} outside the solution's {} modes", mode,
            solution.Z.cols());
    require(solution.omega(mode) > 0.0,
            "mode_sensitivities: mode index {} is a rigid-body mode (ω = 0)", mode);
    Z.col(i) = solution.Z.col(mode);
    omega(i) = solution.omega(mode);
    lambda(i) = omega(i) * omega(i);
  }
  ModeSensitivities result{.eigenvalue = Matrix(k, Eigen::Index(parameters.size())),
                           .frequency = Matrix(k, Eigen::Index(parameters.size()))};
  for (std::size_t j = 0; j < parameters.size(); ++j) {
    const SystemMatrixDerivative d =
        system_matrix_derivative(s, parameters[j], steps.empty() ? 0.0 : steps[j]);
    require(d.K.rows() == Z.rows(),
            "mode_sensitivities: the solution's shapes have {} rows, the structure {} DOFs",
            Z.rows(), d.K.rows());
    const Matrix dKZ = d.K * Z, dMZ = d.M * Z;
    const Vector phi_dK_phi = (Z.array() * dKZ.array()).colwise().sum().transpose();
    const Vector phi_dM_phi = (Z.array() * dMZ.array()).colwise().sum().transpose();
    const auto col = Eigen::Index(j);
    result.eigenvalue.col(col) = phi_dK_phi - lambda.cwiseProduct(phi_dM_phi);
    result.frequency.col(col) =
        result.eigenvalue.col(col).cwiseQuotient(4.0 * std::numbers::pi * omega);
  }
  return result;
}

}  // namespace quell
