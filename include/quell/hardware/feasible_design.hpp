// A controller the real actuators can deliver (issue 7, "Feasible design"): an H∞
// mixed-sensitivity design (Skogestad & Postlethwaite, "Multivariable Feedback Control", 2nd
// ed., §3.8 and §9.3; the generalized plant of docs/hinf-designs.md) whose effort weights come
// from the actuators' torque limits, Wu_j(s) = (ρ/τ_j)·S(s), and a bounded-effort iteration on
// the one scale ρ: bisection (in log ρ) for the smallest ρ whose controller, run in the
// sampled-data loop WITH the actuators' saturation, the sensor chain and the loop delay on the
// FULL plant under the stated disturbance (hardware_loop.hpp), keeps every actuator inside its
// envelope. Smaller ρ weighs the effort less: more attenuation, more torque.
//
//   FeasibleDesignProblem p{.design_plant = bmdc, .verification_plant = full, ...};
//   const FeasibleDesign f = design_feasible(p);
//   f.controller            // discrete, Ts: run it with StateSpaceController
//   f.verification          // the saturated, delayed run on the full plant
//   f.rho, f.steps          // the accepted scale and every ρ tried
//
// The generalized plant (design_plant G, continuous, with the named signals):
//   y = G [s_d·d̃; u] + Wn n,   z = [Ws y; Wu_1 u_1; …; Wu_m u_m],   u = K y (MATLAB's sign),
// w = [d̃; n], where s_d = disturbance_scale makes w = 1 the disturbance's size.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quell/control/hinfsyn.hpp"
#include "quell/hardware/hardware_loop.hpp"
#include "quell/lti/c2d.hpp"

namespace quell::hardware {

// The largest effort an actuator can give: an ideal one its limit; a motor N times the largest
// torque of its dynamic table (the envelope's value at the table's lowest speed and
// acceleration, where the torque is largest: 700 N·m for the MST342C02 with 100:1). Throws
// InvalidArgument for an unlimited actuator (no τ to weigh).
double torque_limit(const ActuatorSpec& actuator);

// S(s) of the effort weight: makeweight(1, {.frequency, .magnitude = √hf}, hf, order): 1 at DC
// (|u_j| ≈ τ_j/ρ costs as much as w = 1) rising to hf above `frequency`: the roll-off that keeps
// the controller off the modes the design model does not have (|Wn·Wu| > γ|Δ|).
struct EffortShape {
  double frequency = 100.0;  // rad/s, > 0
  double hf = 1e4;           // > 1
  int order = 2;             // ≥ 1
};

struct FeasibleDesignProblem {
  StateSpace design_plant;        // continuous (the reduced model): the named inputs → measured
  StateSpace verification_plant;  // continuous (the full model): the same names, the performance
                                  // outputs and the motors' rate/acceleration outputs
  std::vector<std::string> disturbances, controls, measured, performance;
  double disturbance_scale = 1.0;  // s_d > 0: units of each disturbance per unit of w
  StateSpace Ws;                   // performance weight on the measured outputs (SISO or MIMO)
  StateSpace Wn;                   // sensor-noise weight (SISO: one per measured output)
  EffortShape effort;
  HardwareSetup hardware;  // one actuator per control (their τ_j), the sensor, the loop delay
  double Ts = 1e-3;        // s, the controller's sample time
  C2dOptions controller_method = {.method = Discretization::tustin};
  Matrix disturbance;  // samples × disturbances on t_k = k·Ts: the verification run
};

struct FeasibleDesignOptions {
  double rho_min = 1e-2, rho_max = 1e4;  // the bracket of ρ, 0 < rho_min < rho_max
  // Stop when rho_high/rho_low ≤ 1 + rho_tol (the accepted ρ is within that factor of the
  // smallest feasible one, if feasibility is monotone in ρ, which the bisection assumes).
  double rho_tol = 0.1;
  int max_iterations = 30;  // hinfsyn solves in all, brackets included
  // A candidate is feasible when its largest |request|/limit is ≤ this (≤ 1: some headroom).
  double max_ratio = 1.0;
};

// One candidate ρ.
struct DesignStep {
  double rho = 0.0;
  bool synthesized = false;  // hinfsyn succeeded (else `reason`)
  bool stable = false;       // the continuous loop on the verification plant
  bool diverged = false;     // the sampled run with the hardware
  double worst_ratio = 0.0;  // max over the actuators of |request|/limit
  bool feasible = false;     // synthesized, stable, not diverged, every actuator feasible with
                             // worst_ratio ≤ max_ratio
  double gamma = 0.0;
  Vector rms;  // performance outputs of the run
  std::string reason;
};

struct FeasibleDesign {
  bool found = false;  // some ρ in the bracket is feasible (else only torque_limits and steps)
  double rho = 0.0;    // the accepted (smallest feasible) ρ
  std::vector<double> torque_limits;     // τ_j per control
  std::optional<HinfResult> hinf;        // the design at ρ
  std::optional<StateSpace> controller;  // c2d(hinf->K, Ts, controller_method)
  HardwareLoopResult verification;       // its run on the verification plant with the hardware
  std::vector<DesignStep> steps;         // every ρ tried, in order
};

// The generalized plant above for a given ρ (the design_feasible building block, exposed for
// tests and the CLI). Throws InvalidArgument for an unknown signal name (listing the valid
// ones), a control without an actuator, a design plant that is discrete, and as augw.
StateSpace feasible_generalized_plant(const FeasibleDesignProblem& problem, double rho);

// The bisection: ρ_max first (not feasible: found = false), then ρ_min (feasible: accepted),
// then the geometric mean of the bracket until the stop rule. Throws InvalidArgument for
// options out of range and as feasible_generalized_plant and HardwareLoop; a failed synthesis
// at some ρ is a step that is not feasible, not an error.
FeasibleDesign design_feasible(const FeasibleDesignProblem& problem,
                               const FeasibleDesignOptions& options = {});

}  // namespace quell::hardware
