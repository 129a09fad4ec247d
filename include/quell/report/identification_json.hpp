// An identification as JSON: the stabilization diagram in the form of `quell modes --json` and
// the "identify" section of results.json (docs/results-json.md). Non-finite numbers are the
// strings of quell::json_number.
#pragma once

#include <nlohmann/json.hpp>

#include "quell/identification/stabilization_diagram.hpp"
#include "quell/study/identify_stage.hpp"

namespace quell::report {

// {"frequency_hz", "frequency", "damping"}.
nlohmann::json identified_mode_json(const IdentifiedMode& mode);

// {"block_rows", "orders": [{"order", "poles": [{"frequency_hz", "frequency", "damping",
// "stable_frequency", "stable_damping", "stable_shape", "stable"}]}], "selected": [{...,
// "stable_orders", "shape"}]}.
nlohmann::json stabilization_diagram_json(const StabilizationDiagram& diagram);

// {"method", "Ts", "samples", "order", "singular_values", "modes", "stabilization",
// "model_modes", "pairs", "mac"} (docs/results-json.md "identify").
nlohmann::json identification_json(const study::StudyIdentification& identification,
                                   const study::IdentifySpec& spec);

}  // namespace quell::report
