// The hardware stage of `quell run` (docs/case-file.md): the controller of the controller stage
// sampled at the disturbance's dt and run in the sampled-data loop with the case's actuators,
// sensor chain and loop delay (quell/hardware/hardware_loop.hpp), against the ideal continuous
// loop; the controller effort against the actuator envelope.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "case_file.hpp"
#include "report.hpp"
#include "run_control.hpp"

namespace quell::cli {

nlohmann::json hardware_stage(const Case& c, const ModalModel& modes, const PlantSpecs& specs,
                              const StateSpace& full, const ControlLoops& loops,
                              const TimeSeries& d, const std::filesystem::path& dir,
                              Figures& figures);

}  // namespace quell::cli
