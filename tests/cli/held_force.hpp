// The disturbance record of the hardware-loop CLI tests (quell hil, quell pil): a seeded uniform
// force in [−1, 1] held 10 samples, on the grid k·dt, k = 0 … samples − 1, as CSV "t,d".
#pragma once

#include <fmt/format.h>

#include <random>
#include <string>

namespace quell::testing {

inline std::string held_force_csv(int samples, double dt) {
  std::mt19937 generator(2026);
  std::uniform_real_distribution<double> force(-1.0, 1.0);
  std::string csv = "t,d\n";
  double value = 0.0;
  for (int k = 0; k < samples; ++k) {
    if (k % 10 == 0) value = force(generator);
    csv += fmt::format("{:.17g},{:.17g}\n", k * dt, value);
  }
  return csv;
}

}  // namespace quell::testing
