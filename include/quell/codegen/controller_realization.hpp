// A controller prepared for single-precision real-time code: discretized at the loop's rate and
// brought into a realization whose coefficients survive rounding to float32 — balanced (the
// stable part; the marginal or unstable part split off first, as quell::reduce_controller) or
// modal (real block-diagonal: one 1×1 block per real pole, one 2×2 block [a b; −b a] per complex
// pair, one 2×2 block on an orthonormal basis per nearly defective real pair, so one step costs
// O(n) for A).
//
//   const ControllerRealization r = realize_controller(K, {.Ts = 1e-3});
//   r.controller            // discrete, Ts = 1e-3, blocks r.blocks on the diagonal of A
//   r.integrating           // the states of marginal/unstable modes (held by anti-windup)
#pragma once

#include <string_view>
#include <vector>

#include "quell/lti/c2d.hpp"
#include "quell/lti/state_space.hpp"

namespace quell::codegen {

enum class RealizationForm { balanced, modal };

// Parses "balanced" | "modal" (InvalidArgument otherwise, listing the choices).
RealizationForm parse_realization_form(std::string_view name);
const char* to_string(RealizationForm form);

struct RealizationOptions {
  // Sample time [s] for a continuous controller (> 0); for a discrete one 0 or its own Ts.
  double Ts = 0.0;
  C2dOptions discretization{.method = Discretization::tustin};
  RealizationForm form = RealizationForm::modal;
  // Poles with Re λ ≥ −stability_margin [rad/s] (discrete: |z| ≥ e^{−margin·Ts}) are marginal or
  // unstable: split off (balanced) and marked integrating (both forms).
  double stability_margin = 1e-3;
};

struct ControllerRealization {
  StateSpace controller;  // discrete, A block diagonal (exact zeros outside the blocks)
  RealizationForm form = RealizationForm::modal;
  std::vector<Eigen::Index> blocks;  // sizes of the diagonal blocks of A, in order
  std::vector<bool> integrating;     // per state: part of a marginal or unstable mode
  ComplexVector continuous_poles;    // of the controller before discretization (empty if discrete)
  double transformation_condition = 1.0;  // cond₂ of the similarity applied (modal form)
};

// The largest admissible sample time for a continuous controller: Ts < π / max|λ| (Nyquist for
// the fastest pole: its frequency must stay below π/Ts); +inf for a static gain or poles at 0.
double max_sample_time(const StateSpace& continuous_controller);

// Throws InvalidArgument: a continuous controller without Ts > 0, a discrete one with another
// Ts, Ts ≥ max_sample_time (the message gives the maximum), a negative margin, the balanced form
// of a discrete controller that is not stable; NumericalError when the modal eigenvector matrix
// is too ill-conditioned (cond > 1e10: near-defective poles, use balanced) or the balanced
// realization fails. Signals (names) are kept; states are named m1.. (modal) or b1.. (balanced).
ControllerRealization realize_controller(const StateSpace& controller,
                                         const RealizationOptions& options);

}  // namespace quell::codegen
