// FE model updating by the sensitivity method (Friswell and Mottershead, "Finite Element Model
// Updating in Structural Dynamics", 1995, ch. 7): structure parameters p, within bounds, fitted
// to target natural frequencies f̃ᵢ by bounded nonlinear least squares (Ceres Solver,
// Levenberg–Marquardt trust region with box constraints) on the weighted relative errors
//
//   rᵢ(x) = wᵢ (fᵢ(p(x)) − f̃ᵢ) / f̃ᵢ,      min ½ Σ rᵢ²  subject to lo ≤ p ≤ hi,
//
// with the analytic Jacobian ∂rᵢ/∂xⱼ = (wᵢ/f̃ᵢ)·(∂fᵢ/∂pⱼ)·(dpⱼ/dxⱼ) of eigenvalue_sensitivity.hpp.
// The parameters are scaled: xⱼ = ln pⱼ when lo > 0 (then ∂rᵢ/∂xⱼ ≈ wᵢ ∂ln fᵢ/∂ln pⱼ, free of
// units), else xⱼ = pⱼ/(hi − lo). Each evaluation pairs the targets with the computed modes anew
// (update_targets.hpp), so a mode keeps its target when frequencies cross.
//
// Identifiability: the singular values σₖ and right singular vectors vₖ of the scaled
// sensitivity matrix S = ∂r/∂x at the fit. A (near-)zero σₖ is a combination vₖ of the scaled
// parameters the targets do not determine (e.g. E and ρ of a uniform beam: only E/ρ moves the
// frequencies). Noise: target errors f̃ᵢ = fᵢ(p*)(1 + δᵢ) move the residuals by εᵢ ≈ −wᵢδᵢ, and the
// linearized fit moves by Δx = S⁺ε, so ‖Δx‖₂ ≤ ‖ε‖₂/σ_min (first order in δ).
//
//   const Structure s = read_structure("beam.yaml");
//   const UpdateResult r = update_structure(s, {{parse_structure_parameter(s, "materials.steel.E"),
//                                                1e11, 3e11}}, read_update_targets("t.yaml"));
//   r.parameters[0].fitted, r.targets[0].fitted, r.singular_values, r.structure
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "quell/fem/structure.hpp"
#include "quell/fem/structure_parameter.hpp"
#include "quell/linalg/types.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/updating/update_targets.hpp"

namespace quell {

struct ParameterBounds {
  fem::StructureParameter parameter;
  double lower = 0.0;  // admissible (≥ 0 for masses, inertias, joint stiffnesses; else > 0)
  double upper = 0.0;  // > lower, finite
};

struct UpdateOptions {
  // Modes computed per evaluation (rigid included); 0: the rigid ones + the targets (pairing
  // order), the largest target mode (mode), the rigid ones + 2·targets + 4 (kind, mac); at most
  // the number of DOFs.
  Eigen::Index modes = 0;
  int max_iterations = 50;             // Ceres iterations, ≥ 1
  double function_tolerance = 1e-14;   // Ceres: |Δcost|/cost below it stops
  double gradient_tolerance = 1e-14;   // Ceres: projected gradient (max norm) below it stops
  double parameter_tolerance = 1e-12;  // Ceres: |Δx|/(|x| + tol) below it stops
  // The modal solve of each evaluation (modes as above): dense up to 300 DOFs (all of them), the
  // sparse shift-invert Lanczos beyond, which the repeated solves of a fit make worth it sooner
  // than for one analysis.
  ModalOptions modal{.dense_limit = 300};
};

struct ParameterFit {
  std::string path;  // canonical (fem::StructureParameter::path)
  double initial = 0.0, fitted = 0.0, lower = 0.0, upper = 0.0;
  bool log_scaled = false;  // x = ln p (lower > 0), else x = p/(upper − lower)
  bool at_bound = false;    // fitted within 1e-9 (relative) of lower or upper
};

struct TargetFit {
  double target = 0.0;  // f̃ [Hz]
  double weight = 1.0;
  double initial = 0.0;       // f of the paired mode of the initial structure [Hz]
  double fitted = 0.0;        // f of the paired mode of the fitted structure [Hz]
  int mode = 0;               // the fitted structure's paired mode, 1-based (rigid modes counted)
  std::optional<double> mac;  // pairing mac: the pair's MAC at the fit
  double error() const { return (fitted - target) / target; }  // relative
};

struct UpdateResult {
  fem::Structure structure;  // the input with the fitted values
  std::vector<ParameterFit> parameters;
  std::vector<TargetFit> targets;
  Matrix sensitivity;      // targets × parameters: S = ∂r/∂x at the fit (scaled parameters)
  Vector singular_values;  // parameters, descending (zeros when parameters > targets)
  Matrix directions;       // parameters × parameters: column k is vₖ of σₖ
  int iterations = 0;
  bool converged = false;                       // a tolerance was met (not the iteration limit)
  std::string stop_reason;                      // Ceres's message
  double initial_cost = 0.0, final_cost = 0.0;  // ½ Σ rᵢ²
};

// Fits `bounds`' parameters of s to `targets`. Throws InvalidArgument for no parameters, a
// parameter twice, an empty or inverted or inadmissible bound ("parameter 'P': bounds [lo, hi]
// ..."), an initial value outside its bounds, more targets than the modes computed ("12
// targets, but only 10 flexible modes are computed"), a target mode outside them, invalid
// options; InvalidArgument naming the DOF for an unknown MAC DOF address; NumericalError when a
// target finds no mode (MAC below the threshold, fewer modes of its kind) for the initial
// structure, or the solver fails; what assemble and modal_analysis throw for s.
UpdateResult update_structure(const fem::Structure& s, std::span<const ParameterBounds> bounds,
                              const UpdateTargets& targets, const UpdateOptions& options = {});

}  // namespace quell
