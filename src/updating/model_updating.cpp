// FE model updating by the sensitivity method (Friswell and Mottershead 1995, ch. 7): bounded
// nonlinear least squares on the weighted relative frequency errors, solved by Ceres Solver's
// Levenberg–Marquardt trust region with box constraints, the Jacobian from the analytic
// eigenvalue sensitivities (Fox and Kapoor 1968).
#include "quell/updating/model_updating.hpp"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

#include "quell/base/error.hpp"
#include "quell/linalg/svd.hpp"
#include "quell/updating/eigenvalue_sensitivity.hpp"
#include "updating/target_matcher.hpp"

namespace quell {
namespace {

// A fitted value this close (relative to the bound's magnitude, or the width for a bound at 0)
// to a bound is reported as at the bound: Ceres's projection puts it there to rounding.
constexpr double kAtBound = 1e-9;

// x = ln p (lower > 0: p spans decades and ∂r/∂x is the unit-free ∂ln f/∂ln p), else
// x = p / width with width = upper − lower.
struct Scaling {
  bool log = false;
  double width = 1.0;
  double x(double p) const { return log ? std::log(p) : p / width; }
  double p(double x) const { return log ? std::exp(x) : x * width; }
  double dp_dx(double p) const { return log ? p : width; }
};

struct Evaluation {
  fem::Structure structure;
  fem::FeModel fe;
  ModalSolution solution;
  updating::TargetPairs pairs;
  Vector frequencies;  // of the paired modes [Hz]
  Vector residuals;
  Matrix jacobian;  // ∂r/∂x (when asked for)
};

// The residuals rᵢ(x) = wᵢ (fᵢ − f̃ᵢ)/f̃ᵢ and their Jacobian, as a Ceres cost function of one
// parameter block (the scaled parameters).
class FrequencyResiduals final : public ceres::CostFunction {
 public:
  FrequencyResiduals(const fem::Structure& s, std::vector<fem::StructureParameter> parameters,
                     std::vector<Scaling> scaling, std::vector<double> widths,
                     const UpdateTargets& targets, const updating::TargetMatcher& matcher,
                     const ModalOptions& modal)
      : structure_(s),
        parameters_(std::move(parameters)),
        scaling_(std::move(scaling)),
        widths_(std::move(widths)),
        targets_(targets),
        matcher_(matcher),
        modal_(modal) {
    set_num_residuals(int(targets.targets.size()));
    mutable_parameter_block_sizes()->push_back(int(parameters_.size()));
  }

  Evaluation evaluate(const double* x, bool jacobian) const {
    Evaluation e{.structure = structure_};
    for (std::size_t j = 0; j < parameters_.size(); ++j)
      fem::set_parameter_value(e.structure, parameters_[j], scaling_[j].p(x[j]));
    e.fe = fem::assemble(e.structure);
    e.solution = modal_analysis(e.fe, modal_);
    if (!e.solution.converged)
      throw NumericalError("model updating: the modal solve did not converge");
    e.pairs = matcher_.pair(e.fe, e.solution);
    const auto m = Eigen::Index(targets_.targets.size());
    e.frequencies.resize(m);
    e.residuals.resize(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const FrequencyTarget& t = targets_.targets[std::size_t(i)];
      e.frequencies(i) = e.solution.omega(e.pairs.modes[std::size_t(i)]) / (2.0 * std::numbers::pi);
      e.residuals(i) = t.weight * (e.frequencies(i) - t.frequency) / t.frequency;
    }
    if (!jacobian) return e;
    // A parameter at 0 (a mass, an inertia) has no scale of its own: its step is half the bounds'
    // width (the matrices are affine in it, so any step is exact; a large one rounds least).
    std::vector<double> steps(parameters_.size(), 0.0);
    for (std::size_t j = 0; j < parameters_.size(); ++j)
      if (fem::parameter_value(e.structure, parameters_[j]) == 0.0) steps[j] = 0.5 * widths_[j];
    e.jacobian =
        mode_sensitivities(e.structure, e.solution, e.pairs.modes, parameters_, steps).frequency;
    for (Eigen::Index i = 0; i < m; ++i) {
      const FrequencyTarget& t = targets_.targets[std::size_t(i)];
      e.jacobian.row(i) *= t.weight / t.frequency;
    }
    for (std::size_t j = 0; j < parameters_.size(); ++j)
      e.jacobian.col(Eigen::Index(j)) *=
          scaling_[j].dp_dx(fem::parameter_value(e.structure, parameters_[j]));
    return e;
  }

  // A structure the solver's step makes unsolvable (a NumericalError) is a rejected step.
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    try {
      const Evaluation e = evaluate(x[0], jacobians && jacobians[0]);
      Eigen::Map<Vector>(residuals, e.residuals.size()) = e.residuals;
      if (jacobians && jacobians[0])
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            jacobians[0], e.jacobian.rows(), e.jacobian.cols()) = e.jacobian;
      return true;
    } catch (const NumericalError&) {
      return false;
    }
  }

 private:
  const fem::Structure& structure_;
  std::vector<fem::StructureParameter> parameters_;
  std::vector<Scaling> scaling_;
  std::vector<double> widths_;  // upper − lower per parameter
  const UpdateTargets& targets_;
  const updating::TargetMatcher& matcher_;
  ModalOptions modal_;
};

Scaling checked_scaling(const fem::Structure& s, const ParameterBounds& b) {
  const std::string& path = b.parameter.path;
  const bool zero = fem::may_be_zero(b.parameter.field);
  require(std::isfinite(b.lower) && std::isfinite(b.upper) && b.lower < b.upper,
          "parameter '{}': bounds [{}, {}] are empty or inverted (expected lower < upper, both "
          "finite)",
          path, b.lower, b.upper);
  require(b.lower > 0.0 || (zero && b.lower == 0.0),
          "parameter '{}': lower bound {} is inadmissible (expected {} 0)", path, b.lower,
          zero ? ">=" : ">");
  const double value = fem::parameter_value(s, b.parameter);
  require(value >= b.lower && value <= b.upper,
          "parameter '{}': initial value {} outside its bounds [{}, {}]", path, value, b.lower,
          b.upper);
  return b.lower > 0.0 ? Scaling{.log = true} : Scaling{.width = b.upper - b.lower};
}

void check_options(const UpdateOptions& o) {
  require(o.max_iterations >= 1, "model updating: max_iterations must be >= 1, got {}",
          o.max_iterations);
  require(o.modes >= 0, "model updating: modes must be >= 0, got {}", o.modes);
  for (const double tolerance : {o.function_tolerance, o.gradient_tolerance, o.parameter_tolerance})
    require(tolerance > 0.0, "model updating: tolerances must be > 0, got {}", tolerance);
}

bool at_bound(double p, const ParameterBounds& b) {
  auto near = [&](double bound) {
    return std::abs(p - bound) <= kAtBound * (bound != 0.0 ? std::abs(bound) : b.upper - b.lower);
  };
  return near(b.lower) || near(b.upper);
}

// σₖ and vₖ of S padded with zero rows to at least as many rows as columns, so that every
// parameter direction has a singular value (0 for those more parameters than targets leave).
void identifiability(const Matrix& S, UpdateResult& result) {
  Matrix padded = Matrix::Zero(std::max(S.rows(), S.cols()), S.cols());
  padded.topRows(S.rows()) = S;
  SingularValueDecomposition d = svd(padded);
  result.singular_values = std::move(d.sigma);
  result.directions = std::move(d.V);
}

}  // namespace

UpdateResult update_structure(const fem::Structure& s, std::span<const ParameterBounds> bounds,
                              const UpdateTargets& targets, const UpdateOptions& options) {
  check_options(options);
  require(!bounds.empty(), "model updating: no parameters to fit");
  std::vector<fem::StructureParameter> parameters;
  std::vector<Scaling> scaling;
  std::vector<double> widths;
  std::set<std::string> seen;
  for (const ParameterBounds& b : bounds) {
    require(seen.insert(b.parameter.path).second, "parameter '{}': given twice", b.parameter.path);
    scaling.push_back(checked_scaling(s, b));
    parameters.push_back(b.parameter);
    widths.push_back(b.upper - b.lower);
  }
  const fem::FeModel fe = fem::assemble(s);
  const Eigen::Index rigid = fe.rigid_modes.cols();
  ModalOptions modal = options.modal;
  modal.modes =
      updating::TargetMatcher::modes_to_compute(targets, options.modes, rigid, fe.dofs.size());
  require(modal.modes <= fe.dofs.size(),
          "model updating: {} modes asked, the structure has {} DOFs", modal.modes, fe.dofs.size());
  const updating::TargetMatcher matcher(targets, fe, modal.modes, rigid);
  FrequencyResiduals residuals(s, parameters, scaling, widths, targets, matcher, modal);

  std::vector<double> x(parameters.size());
  for (std::size_t j = 0; j < x.size(); ++j)
    x[j] = scaling[j].x(fem::parameter_value(s, parameters[j]));
  const Evaluation initial = residuals.evaluate(x.data(), false);  // bad input throws here

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(&residuals, nullptr, x.data());
  for (std::size_t j = 0; j < x.size(); ++j) {
    problem.SetParameterLowerBound(x.data(), int(j), scaling[j].x(bounds[j].lower));
    problem.SetParameterUpperBound(x.data(), int(j), scaling[j].x(bounds[j].upper));
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.logging_type = ceres::SILENT;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.gradient_tolerance = options.gradient_tolerance;
  solver.parameter_tolerance = options.parameter_tolerance;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE)
    throw NumericalError(fmt::format("model updating: the solver failed: {}", summary.message));

  Evaluation fit = residuals.evaluate(x.data(), true);
  UpdateResult result;
  for (std::size_t j = 0; j < parameters.size(); ++j) {
    const double p = fem::parameter_value(fit.structure, parameters[j]);
    result.parameters.push_back({.path = parameters[j].path,
                                 .initial = fem::parameter_value(s, parameters[j]),
                                 .fitted = p,
                                 .lower = bounds[j].lower,
                                 .upper = bounds[j].upper,
                                 .log_scaled = scaling[j].log,
                                 .at_bound = at_bound(p, bounds[j])});
  }
  for (std::size_t i = 0; i < targets.targets.size(); ++i) {
    const auto k = Eigen::Index(i);
    result.targets.push_back({.target = targets.targets[i].frequency,
                              .weight = targets.targets[i].weight,
                              .initial = initial.frequencies(k),
                              .fitted = fit.frequencies(k),
                              .mode = fit.pairs.modes[i] + 1,
                              .mac = fit.pairs.mac[i]});
  }
  identifiability(fit.jacobian, result);
  result.sensitivity = std::move(fit.jacobian);
  result.structure = std::move(fit.structure);
  result.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.stop_reason = summary.message;
  result.initial_cost = 0.5 * initial.residuals.squaredNorm();
  result.final_cost = 0.5 * fit.residuals.squaredNorm();
  return result;
}

}  // namespace quell
