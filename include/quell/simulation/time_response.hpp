// Time responses of state-space models: lsim (arbitrary input), impulse, step and initial, with
// MATLAB's semantics. A continuous model is discretized once for the (uniform) input sample time
// (zoh or foh), then propagated; a discrete model is propagated directly. Results on a grid that
// excites overflow throw NumericalError rather than return non-finite values.
#pragma once

#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/lti/time_series.hpp"

namespace quell {

enum class InputHold { zoh, foh };

struct LsimOptions {
  InputHold hold = InputHold::zoh;  // inter-sample behaviour of u for a continuous model
  Vector x0;                        // initial state; empty = zero
  bool keep_states = false;         // fill SimulationResult::x (samples × n; memory!)
  // Threads for the independent groups of states (a modal model's modes); 0: one per 16 states
  // up to the cores, on records of ≥ 2^16 samples, else one. The result does not depend on it
  // beyond the rounding of the sum of the groups' outputs.
  int threads = 0;
};

struct SimulationResult {
  Vector t;  // samples
  Matrix y;  // samples × p
  Matrix x;  // samples × n when keep_states, else empty
};

// u is samples × m on the time grid t (uniform to 1e-6 relative for a continuous model; for a
// discrete model the spacing must equal Ts). Throws InvalidArgument otherwise, or if x0 is neither
// empty nor n long. The hold is ignored for a discrete model; with foh the states returned are
// those of the continuous model. Cost per sample: the input and output terms as matrix products
// over blocks of 1024 samples, plus Φ·x, which exploits a block-diagonal Φ (a modal model).
// Throws InvalidArgument for options.threads < 0.
SimulationResult lsim(const StateSpace& sys, const Matrix& u, const Vector& t,
                      const LsimOptions& options = {});

// The same on a TimeSeries; the output series is named after sys's outputs.
TimeSeries lsim(const StateSpace& sys, const TimeSeries& input, const LsimOptions& options = {});

// A uniform grid from 0 long enough for the slowest mode to settle and fine enough for the fastest
// (as MATLAB impulse/step and Octave's __sim_horizon__ choose theirs); `max_points` (≥ 2) caps
// its length. The rule, with the poles λ (log(z)/Ts for a discrete model) ignoring those below
// 1e-10·max|λ|: step π/(10·max|λ|) (Ts for a discrete model); horizon the largest 7/|Re λ|, or
// ten periods for a pole on the imaginary axis (10 s if there is none); at least 100 points for
// a continuous model; when capped the step is kept and the horizon shortened (no aliasing).
Vector default_time_grid(const StateSpace& sys, Eigen::Index max_points = 100000);

// Impulse, step and initial start from t = 0: t(0) must be 0 (InvalidArgument otherwise), the
// rest of the grid is checked as by lsim.

// Response to a unit impulse in each input in turn (one result per input), zero initial state.
// Continuous: y(t) = C e^{At} B (the D δ(t) term is disregarded, as MATLAB). For a discrete model
// the input is the unit-area pulse 1/Ts at k = 0, as MATLAB (y[0] = D/Ts, y[k] = C A^{k−1} B/Ts;
// Octave's control package uses the unit-height pulse, i.e. Ts times this).
std::vector<SimulationResult> impulse(const StateSpace& sys, const Vector& t);

// Response to a unit step in each input in turn, zero initial state.
std::vector<SimulationResult> step(const StateSpace& sys, const Vector& t);

// Free response from x0 (zero input); x0 must have n entries.
SimulationResult initial(const StateSpace& sys, const Vector& x0, const Vector& t);

}  // namespace quell
