// Linear-quadratic-Gaussian output feedback: the observer-based controller of a regulator gain K
// and a Kalman gain L (MATLAB lqgreg / lqg), and its closed loop with a plant.
//
//   const LqgDesign d = lqg(plant, {.Q = Q, .R = R, .Qn = Qn, .Rn = Rn});
//   const ClosedLoop loop = close_loop(plant, d.controller, {0}, {0});
//   loop.stable  // true: the separation principle, checked on the assembled loop
//
// Used where only some outputs are measured (on the real arm, the tip accelerometer: an
// acceleration output with D ≠ 0), since full-state feedback is not realizable there.
#pragma once

#include <vector>

#include "quell/control/lqe.hpp"
#include "quell/control/lqr.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

// The controller from the measurements y to the controls u (MATLAB lqgreg(kest, K) with the
// estimator of quell::lqe):
//   x̂' = A x̂ + B u + L (y − C x̂ − D u),  u = −K x̂,
// i.e. x̂' = (A − B K − L C + L D K) x̂ + L y, u = −K x̂ (the same difference equation in
// discrete time, with the predictor gain L). `plant` maps the m controls to the p measurements;
// K m×n, L n×p (InvalidArgument otherwise, or when not finite). The result has the plant's sample
// time, inputs named after the plant's outputs, outputs after its inputs, states xhat1..xhatn.
StateSpace lqg_regulator(const StateSpace& plant, const Matrix& K, const Matrix& L);

struct LqgWeights {
  Matrix Q, R, N;     // regulator: n×n, m×m, n×m (empty = 0), as lqr
  Matrix G;           // process noise input n×g; empty = B (noise on the controls, MATLAB lqg)
  Matrix Qn, Rn, Nn;  // noise covariances g×g, p×p, g×p (empty = 0), as lqe
};

struct LqgDesign {
  StateSpace controller;  // lqg_regulator(plant, regulator.K, estimator.L)
  LqrResult regulator;
  LqeResult estimator;
  ComplexVector closed_loop_poles;  // of the plant with the controller (eig(A − BK) ∪ eig(A − LC))
};

// lqr(plant, Q, R, N), lqe(plant, G, Qn, Rn, Nn), the controller, and its closed loop with
// `plant` (u = controller(y)), whose stability is checked: NumericalError if it is not stable
// (it is, by the separation principle, unless the assembled loop is numerically degenerate).
// Throws as lqr and lqe.
LqgDesign lqg(const StateSpace& plant, const LqgWeights& weights);

struct ClosedLoop {
  StateSpace sys;       // all plant inputs (each control input with the controller added) →
                        // all plant outputs; states [plant; controller]
  ComplexVector poles;  // eigenvalues of sys.A()
  bool stable = false;  // every pole Re < 0 (continuous) or |.| < 1 (discrete)
  double worst_pole_margin = 0.0;  // max Re λ (continuous) or max |λ| − 1 (discrete)
};

// Closes `controller` (measurements → controls) around `plant`: the plant inputs
// `control_inputs` receive v + controller(y), y = the plant outputs `measured_outputs`
// (0-based; as many as the controller has outputs / inputs). The other inputs (disturbances) pass
// through unchanged; so does v at the control inputs (an input disturbance at the actuator).
// Throws InvalidArgument on sizes or indices, NumericalError for a singular algebraic loop.
// Stability is reported, not required: use it to check a controller on another model (e.g. one
// designed on a reduced model, closed around the full one).
ClosedLoop close_loop(const StateSpace& plant, const StateSpace& controller,
                      const std::vector<Eigen::Index>& control_inputs,
                      const std::vector<Eigen::Index>& measured_outputs);

}  // namespace quell
