// The closed loop of an arm that moves (issue 21, docs/schedule.md "The moving arm"): the plant
// follows a joint trajectory from pose A to pose B, its modal model tabulated at poses on one
// consistent basis (aligned_modal_plants.hpp) and interpolated at the pose of each instant — the
// frozen-pose (quasi-static) linear parameter-varying model, x' = A(θ(t)) x + B(θ(t)) [u; d],
// y = C(θ(t)) x + D(θ(t)) [u; d], which leaves out the terms of the moving basis (θ̇ Φ̇) —
// while a disturbance d drives it, and a controller (fixed, or scheduled at θ(t)) closes the loop.
// The joint moves on the minimum-jerk profile (Flash & Hogan, J. Neuroscience 5(7), 1985),
//   θ(t) = θA + (θB − θA)(10τ³ − 15τ⁴ + 6τ⁵),  τ = t/T,
// at rest at both ends (zero velocity and acceleration). Integrated by the classical 4th-order
// Runge–Kutta method (Hairer, Nørsett, Wanner, "Solving ODEs I", §II.1) with d held over each
// step.
//
//   const MovingLoop r = simulate_moving_loop(grid, plants, controls,
//                                             [&](double q) { return scheduled_controller_at(c, q);
//                                             },
//                                             {.from = 0, .to = pi / 2, .duration = 2}, d, 1e-4);
#pragma once

#include <functional>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

struct JointMove {
  double from = 0.0;      // θA
  double to = 0.0;        // θB
  double duration = 0.0;  // T [s] > 0; at rest at θB after it
};

// θ(t) of the minimum-jerk move (θA before 0, θB after T).
double joint_position(const JointMove& move, double t);

struct MovingLoop {
  Vector t;               // samples: 0, dt, 2dt, …
  Vector pose;            // θ(t)
  Matrix y;               // samples × plant outputs
  Matrix u;               // samples × controls
  Vector rms;             // each output's RMS over the run
  Vector peak_u;          // each control's largest |u|
  bool diverged = false;  // a state left 1e12 (the run stops there)
};

// `plants`: the plant at each grid value (strictly increasing `grid` covering the move; same
// sizes and signals; inputs: the `controls` first, then the disturbances — d's columns), all
// outputs measured. `controller_at(θ)`: a strictly proper continuous controller (outputs → the
// controls; D = 0). `disturbance`: samples × (inputs − controls), sample k held over [k dt,
// (k+1) dt); the run has as many samples. Throws InvalidArgument naming the argument for sizes,
// a discrete plant or controller, a controller with D ≠ 0, dt ≤ 0, a move outside the grid.
MovingLoop simulate_moving_loop(const std::vector<double>& grid,
                                const std::vector<StateSpace>& plants, Eigen::Index controls,
                                const std::function<StateSpace(double)>& controller_at,
                                const JointMove& move, const Matrix& disturbance, double dt);

}  // namespace quell
