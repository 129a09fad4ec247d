// An array of uncertain models (MATLAB's uss arrays: usample over a grid, stack; Robust Control
// Toolbox, "Array of Uncertain Models"): what does not enter M, C, K affinely (a pose, a beam's
// thickness with EI ∝ t³, a geometry) sampled or gridded, each member one exact LFT P–Δ
// (uncertain_model.hpp) of the same family of Δ. The analyses take it as one model
// (robstab_array.hpp, wcgain_array.hpp, monte_carlo_array.hpp): one result per member and the
// worst; plain plants (no Δ) make it a multi-model verification of one controller.
#pragma once

#include <string>
#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell {

struct UncertainModelArray {
  // The array's own (non-affine) variables, e.g. {"t"} for a thickness; may be empty.
  std::vector<std::string> variables;
  std::vector<UncertainModel> members;
  // Per member the variables' values (values[i].size() == variables.size()).
  std::vector<std::vector<double>> values;
};

// Throws InvalidArgument "model array: ..." naming the member and what differs unless the array
// has at least one member, one row of values per member each sized to the variables, and every
// member the same input and output counts (of P) and the same uncertainty as member 0: the same
// value_names, block structure, ranges (nominal, lower, upper of each parameter) and loop delays'
// max_delay and inputs. The members may differ in states.
void check(const UncertainModelArray& array);

// The array of plain plants (UncertainModel{.P = G}, no parameters, no variables): one
// controller checked against a set of plants (multi-model verification). Throws as check.
UncertainModelArray plant_array(const std::vector<StateSpace>& plants);

}  // namespace quell
