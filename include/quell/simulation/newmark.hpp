// Newmark time integration of a second-order structural model M q̈ + C q̇ + K q = F u — the "FEA
// transient" reference of thesis sections 3.8–3.11 — with the γ-form parameters ANSYS uses
// (TINTP; thesis eq. 2-10): β = ¼(1 + γ)², δ = ½ + γ. γ = 0 is the trapezoidal (average
// acceleration) rule: second-order accurate, no numerical damping; γ > 0 damps high frequencies.
//
//   const SecondOrderSystem s = second_order_model(fe, inputs, outputs, {});
//   const TimeSeries y = newmark(s, read_csv("u.csv"));   // γ = 0.005 as the thesis
#pragma once

#include <functional>

#include "quell/lti/second_order_system.hpp"
#include "quell/lti/time_series.hpp"

namespace quell {

struct NewmarkOptions {
  double gamma = 0.005;  // the thesis's (and ANSYS's) default; γ ≥ 0
  Vector q0, v0;         // initial displacement and velocity (empty = zero), n entries each
  // Called every ~1% of the steps with the fraction done (0..1], e.g. for a progress bar.
  std::function<void(double)> progress;
};

// Integrates `system` on the time grid of `u` (uniform to 1e-6 relative, ≥ 2 samples, one column
// per input, in the system's input order) and returns the outputs (named after the system's)
// at every sample. The initial acceleration solves M q̈0 = F u0 − C v0 − K q0. The input is
// linear between samples; base motion (absolute outputs of base-acceleration inputs) is its
// exact double integral. The effective stiffness K + M/(βΔt²) + δC/(βΔt) is factored once
// (sparse LDLᵀ). Throws InvalidArgument for sizes, a non-uniform grid or γ < 0 (naming them),
// NumericalError if M or the effective stiffness is singular or the response overflows.
TimeSeries newmark(const SecondOrderSystem& system, const TimeSeries& u,
                   const NewmarkOptions& options = {});

}  // namespace quell
