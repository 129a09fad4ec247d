// A first-order bound on how far the float32 controller's commands can drift from the exact
// (double) ones of the same realization over a run of N samples, per unit of measurement
// amplitude. The generated step computes u = C x + D y, d = Ã x + B y (Ã = A − I, the increment
// form), x ← x + d. With u = 2⁻²⁴ (float32 unit roundoff), the standard dot-product bound
// |fl(aᵀb) − aᵀb| ≤ γ_L |a|ᵀ|b|, γ_L ≈ L·u (Higham, Accuracy and Stability of Numerical
// Algorithms, 2nd ed., 2002, §3.1, eq. 3.5), and the rounding of every coefficient and of y
// adding u each, the local errors of one step are
//   |e_i| ≤ (L_i + 2) u (Σ_j |Ã_ij| x̄_j + Σ_l |B_il|) + u x̄_i      (state i, L_i terms)
//   |f_i| ≤ (L_i + 2) u (Σ_j |C_ij| x̄_j + Σ_l |D_il|)              (command i)
// with x̄_j = Σ_{t<N} Σ_l |(A^t B)_jl| the largest |x_j| for ‖y‖∞ ≤ 1. The state error obeys
// δ[k+1] = A δ[k] + e[k] (first order), so the command error is bounded by
//   |Δu_i| ≤ Σ_j M_ij ē_j + f̄_i,   M_ij = Σ_{t<N} |(C A^t)_ij|
// (the ℓ1 norm of the state-to-output map over the horizon; the classical finite-wordlength
// analysis, e.g. Gevers & Li 1993, ch. 3, and Williamson, Digital Control and Implementation,
// 1991, ch. 8). The bound holds without saturation (the clamp makes the loop nonlinear).
//
//   const Float32ErrorBound b = float32_error_bound(realization, 2000);
//   // max_k |u_float[k] − u_double[k]| ≤ b.bound · max_k ‖y[k]‖∞ over 2000 samples
#pragma once

#include "quell/codegen/controller_realization.hpp"

namespace quell::codegen {

struct Float32ErrorBound {
  double bound = 0.0;        // max over commands of per_command
  Vector per_command;        // bound on |Δu_i| for ‖y‖∞ ≤ 1
  Vector state_peak;         // x̄_j
  Eigen::Index horizon = 0;  // samples N actually summed (stops early once A^t has decayed)
  bool converged = false;    // the sums had converged before N (a stable controller)
};

// Throws InvalidArgument for a continuous model or horizon < 1.
Float32ErrorBound float32_error_bound(const ControllerRealization& realization,
                                      Eigen::Index horizon);

}  // namespace quell::codegen
