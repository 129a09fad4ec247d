// A float32 bound for the generated scheduled controller (scheduled_c99_emitter.hpp): the
// frozen-time extension of float32_error_bound.hpp. At each pose of the grid refined by
// `between` values inside every interval (refined_grid), the frozen controller
// discrete_controller_at(θ) has the LTI bound b(θ) of float32_error_bound (Higham 2002, §3.1;
// Gevers & Li 1993, ch. 3); the scheduled step forms each coefficient as Σ_c w_c X_c over the
// 2^v corners with weights computed in float32 from the clamped θ and the float grid, which adds
// at most 2^v + v + 6 unit roundoffs to the L + 2 of a dot product of L terms (L = n + p, the
// longest row), so
//   bound = max_θ b(θ) · (L + 2^v + v + 8) / (L + 2).
// It is first order and frozen-time: it bounds the drift of the float32 run from the double one
// (ScheduledSampledController) for θ that moves slowly against the controller's dynamics, over N
// samples, per unit of max ‖y‖∞ (the measurements; θ enters through the weights only).
#pragma once

#include "quell/codegen/float32_error_bound.hpp"
#include "quell/schedule/discrete_schedule.hpp"

namespace quell::codegen {

struct ScheduledFloat32Bound {
  double bound = 0.0;         // the bound above, per unit of measurement amplitude
  double frozen = 0.0;        // max_θ b(θ)
  std::vector<double> worst;  // the θ of that maximum
  double inflation = 1.0;     // (L + 2^v + v + 8) / (L + 2)
  Eigen::Index poses = 0;     // frozen controllers bounded
};

// Throws InvalidArgument for between < 0, horizon < 1, and as check_discrete_schedule.
ScheduledFloat32Bound scheduled_float32_error_bound(const DiscreteSchedule& schedule, int between,
                                                    Eigen::Index horizon);

}  // namespace quell::codegen
