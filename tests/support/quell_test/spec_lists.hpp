// Test helper: plant specs from their texts (quell/modal/plant_spec.hpp).
#pragma once

#include <string>
#include <vector>

#include "quell/modal/plant_spec.hpp"

namespace quell::testing {

inline std::vector<InputSpec> inputs(const std::vector<std::string>& texts) {
  std::vector<InputSpec> specs;
  for (const auto& text : texts) specs.push_back(parse_input_spec(text));
  return specs;
}

inline std::vector<OutputSpec> outputs(const std::vector<std::string>& texts) {
  std::vector<OutputSpec> specs;
  for (const auto& text : texts) specs.push_back(parse_output_spec(text));
  return specs;
}

}  // namespace quell::testing
