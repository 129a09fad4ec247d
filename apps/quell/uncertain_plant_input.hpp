// The uncertain plant of `quell wcgain` and `quell robstab --controller`: a second-order model
// from a matrix file (M, K, F, Cd; C, Cv, Ca optional, zero when absent) and its uncertain
// parameters from repeated `--param` options.
#pragma once

#include <string>
#include <vector>

#include "quell/robust/uncertain_model.hpp"

namespace quell::cli {

// M q̈ + C q̇ + K q = F u, y = Cd q + Cv q̇ + Ca q̈ from the variables of a .json or .mat file.
// Throws FileError for a missing M, K, F or Cd, InvalidArgument (naming the file) for sizes that
// disagree.
SecondOrderSystem read_second_order_system(const std::string& path);

// The plant of the file with the parameters (at least one, or none when a delay will be added).
UncertainModel read_uncertain_plant(const std::string& path, const std::vector<std::string>& params,
                                    bool delay = false);

// The plant with a loop delay named "delay" of at most `max_delay` s at its last `controls`
// inputs (a controller's commands). Throws InvalidArgument "--delay is ... (expected a finite
// delay > 0)".
UncertainModel with_control_delay(const UncertainModel& plant, double max_delay,
                                  Eigen::Index controls);

}  // namespace quell::cli
