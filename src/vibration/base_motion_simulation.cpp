// The response to a base displacement history: lsim of the base-displacement model
// (base_displacement_model.cpp) — the time-domain half of thesis section 2.2 (Fig. 2.7).
#include <string>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/vibration/transmissibility.hpp"

namespace quell {

TimeSeries simulate_base_motion(const StateSpace& sys, std::string_view base_input,
                                std::string_view output, const TimeSeries& base_displacement,
                                InputHold hold) {
  const StateSpace model = base_displacement_model(sys, base_input, output);
  const Matrix u = base_displacement.values().leftCols(1);
  const SimulationResult y = lsim(model, u, base_displacement.t(), {.hold = hold});
  Matrix values(u.rows(), 2);
  values << u, y.y;
  return TimeSeries(
      base_displacement.t(), std::move(values),
      std::vector<std::string>{base_displacement.names().front(), std::string(output)});
}

}  // namespace quell
