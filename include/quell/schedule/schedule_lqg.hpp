// The point designs of a gain schedule (scheduled_controller.hpp): at each grid value an LQG
// controller (quell/control/lqg.hpp) of the design plant there, with the same weights on the
// same signals at every point, so that the gains vary with the plant only.
//
//   const ScheduledController c = schedule_lqg(
//       "q2", {0, pi / 6, pi / 3, pi / 2}, plants,
//       {.Qy = Qy, .R = Matrix::Identity(2, 2), .Qn = Matrix::Identity(2, 2), .Rn = 1e-8 * I3});
#pragma once

#include <string>
#include <vector>

#include "quell/control/lqg.hpp"
#include "quell/schedule/scheduled_controller.hpp"

namespace quell {

// J = ∫ yᵀQy y + uᵀR u dt on the plant's outputs (lqry's weights, which follow C(θ)); the
// estimator's process noise on the controls (G = B, covariance Qn) and measurement noise Rn.
struct ScheduleWeights {
  Matrix Qy;  // p×p
  Matrix R;   // m×m
  Matrix Qn;  // m×m
  Matrix Rn;  // p×p
};

// One LQG design per grid point: K from lqr(Pᵢ, output_weights(Pᵢ, Qy, R)), L from lqe(Pᵢ, Bᵢ,
// Qn, Rn). `plants` are the design plants (controls → measurements), one per grid point
// (grid_point's numbering), on one consistent basis. Throws InvalidArgument as check_schedule
// and as lqr / lqe (naming the grid point), NumericalError as lqr / lqe (naming the grid point).
ScheduledController schedule_lqg(ScheduleGrid grid, std::vector<StateSpace> plants,
                                 const ScheduleWeights& weights);

// The same over one variable and its grid values.
ScheduledController schedule_lqg(std::string variable, std::vector<double> grid,
                                 std::vector<StateSpace> plants, const ScheduleWeights& weights);

}  // namespace quell
