// The controller stage of `quell run` (docs/case-file.md): the control plant (the measured output,
// optionally relative to another DOF), its reduced design model, an LQG or H∞ mixed-sensitivity
// controller designed on it, and the thesis's FOL/FCL/ROL/RCL verification (sections 4.4–4.5)
// under the case's disturbance; controller reduction and discretization when the case asks.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "case_file.hpp"
#include "quell/control/loop_analysis.hpp"
#include "quell/lti/time_series.hpp"
#include "quell/modal/modal_model.hpp"
#include "report.hpp"

namespace quell::cli {

// What the controller stage hands on to the vibration evaluation.
struct ControlLoops {
  LoopSignals signals;
  LoopComparison loops;
  StateSpace full;            // the control plant (the full model seen by the controller)
  StateSpace K;               // the controller, u = K y (continuous)
  std::string input, output;  // the disturbance and the performance output
};

struct ControlStage {
  nlohmann::json results;
  ControlLoops loops;
};

// The plant the controller sees: every plant input → the measured output (or that output minus
// the same quantity at the DOF `relative_to`), then the `extra` outputs; the modes that no output
// sees (output columns exactly zero) removed exactly (a modal A is block diagonal).
StateSpace control_plant(const Case& c, const ModalModel& modes, const PlantSpecs& specs,
                         const StateSpace& full, const std::vector<OutputSpec>& extra);

// `d` is the disturbance on the grid of the closed-loop runs (one channel, named after the plant
// input it drives). `full` is the plant of the model stage and `modes` its modal model (for an
// output relative to another DOF); `f_hz` the frequency grid of the figures.
ControlStage controller_stage(const Case& c, const ModalModel& modes, const PlantSpecs& specs,
                              const StateSpace& full, const TimeSeries& d, const Vector& f_hz,
                              const std::filesystem::path& dir, Figures& figures);

}  // namespace quell::cli
