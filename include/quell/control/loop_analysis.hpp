// Closed-loop assembly and analysis of a plant with disturbance and control inputs and an
// output-feedback controller (thesis sections 4.4–4.5 and Appendix O, eqs. O-2 and O-4): the
// loop from the disturbances to the performance outputs (the tip, T_yd) and to the control
// efforts (T_ud), its stability, H∞ norms per channel, and the responses to a disturbance time
// series; and the thesis's FOL/FCL/ROL/RCL comparison (full/reduced model, open/closed loop), in
// which a controller designed on the reduced model is also closed around the full-order plant.
//
//   const LoopSignals s{.disturbances = {1}, .controls = {0, 2}, .measured = {0},
//                       .performance = {0}};
//   const LoopAnalysis a = analyze_loop(plant, K, s);
//   a.stable, a.hinf_db          // one value per output of a.disturbance_loop: [tip; τ1; τ2]
//   const LoopResponse r = simulate_loop(a.disturbance_loop, d, t);
//   r.peak                       // max |.| of each output over the run
#pragma once

#include <string>
#include <vector>

#include "quell/control/lqg.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell {

// The signals of the plant by position (0-based): the controller maps the `measured` outputs
// to the `controls` inputs (u = K y, MATLAB hinfsyn's sign: the controller carries its sign);
// `disturbances` are the exogenous inputs and `performance` the outputs to keep small.
struct LoopSignals {
  std::vector<Eigen::Index> disturbances, controls, measured, performance;
};

// The positions of named plant signals (StateSpace::input_index / output_index: InvalidArgument
// listing the valid names for an unknown one).
LoopSignals loop_signals(const StateSpace& plant, const std::vector<std::string>& disturbances,
                         const std::vector<std::string>& controls,
                         const std::vector<std::string>& measured,
                         const std::vector<std::string>& performance);

// The closed loop from the disturbances to [performance outputs; control efforts u = K y],
// states [plant; controller] (as quell::close_loop). Outputs are named after the plant's
// performance outputs and the controller's outputs; inputs after the disturbances. The plant
// and the controller must have the same sample time. Throws InvalidArgument when a position is
// out of range or repeated within its list, or the controller's sizes do not fit the signals;
// NumericalError for a singular algebraic loop.
StateSpace disturbance_loop(const StateSpace& plant, const StateSpace& controller,
                            const LoopSignals& signals);

// The open loop in the same form: the controller replaced by a zero gain (efforts 0), so that
// open and closed loop compare output by output.
StateSpace open_disturbance_loop(const StateSpace& plant, const LoopSignals& signals);

struct LoopAnalysis {
  StateSpace disturbance_loop;     // disturbances → [performance; efforts]
  ComplexVector poles;             // of the whole loop
  bool stable = false;             // every pole Re λ < 0 (continuous) or |λ| < 1 (discrete)
  double worst_pole_margin = 0.0;  // max Re λ (continuous) or max |λ| − 1 (discrete)
  Complex worst_pole;              // the pole attaining it
  // 20·log10 ‖row i of disturbance_loop‖∞ per output (all disturbances together), then of the
  // whole map; +inf for an unstable or marginal loop (quell::norm_hinf).
  std::vector<double> hinf_db;
  double hinf_db_total = 0.0;
};

// The loop of `controller` around `plant` and its analysis. Stability is reported, not
// required (to check a controller on another model). Throws as disturbance_loop.
LoopAnalysis analyze_loop(const StateSpace& plant, const StateSpace& controller,
                          const LoopSignals& signals);

struct LoopResponse {
  SimulationResult response;  // y: samples × [performance; efforts]
  Vector peak;                // max over the samples of |y| per output
};

// The response of a disturbance loop (disturbance_loop, open_disturbance_loop) to the
// disturbances d (samples × disturbances) on the grid t, zero initial state (quell::lsim, zoh;
// a discrete loop needs the spacing Ts). Throws as lsim.
LoopResponse simulate_loop(const StateSpace& loop, const Matrix& d, const Vector& t);

// One of the four models of the thesis's comparison.
struct LoopCase {
  LoopAnalysis analysis;
  LoopResponse response;
};

// FOL, FCL, ROL, RCL (thesis sections 4.4–4.5): the full and the reduced plant, open and closed
// with `controller` (typically designed on the reduced plant), under the same disturbance. The
// full closed loop (FCL) is the check the thesis skipped: a reduced design on the full plant.
struct LoopComparison {
  LoopCase full_open, full_closed, reduced_open, reduced_closed;
};

// `full` and `reduced` must have the same signals (positions in `signals`). A loop that is
// unstable (quell::stability) is analysed but not simulated: its response has no samples and
// its peaks are +inf. Marginal loops (open loops with rigid modes) are simulated. Throws as
// disturbance_loop and lsim.
LoopComparison compare_loops(const StateSpace& full, const StateSpace& reduced,
                             const StateSpace& controller, const LoopSignals& signals,
                             const Matrix& d, const Vector& t);

// A sampled-data check of a continuous design: the plant discretized with zoh at Ts (the
// actuators hold u between samples; the disturbance is held too) and closed with the
// controller discretized by `controller_method` (tustin or zoh, with its prewarp frequency).
struct DiscreteLoop {
  StateSpace plant;       // c2d(plant, Ts, zoh)
  StateSpace controller;  // c2d(controller, Ts, controller_method)
  LoopAnalysis analysis;
};

// Throws as c2d and disturbance_loop (the plant and the controller must be continuous).
DiscreteLoop discretize_loop(const StateSpace& plant, const StateSpace& controller,
                             const LoopSignals& signals, double Ts,
                             const C2dOptions& controller_method = {
                                 .method = Discretization::tustin});

}  // namespace quell
