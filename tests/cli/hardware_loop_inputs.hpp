// The inputs of the hardware-loop CLI tests (quell codegen/hil in test_cli_codegen.cpp, quell pil
// in test_cli_pil.cpp): one plant, one controller and the disturbance record.
#pragma once

#include <fmt/format.h>

#include <random>
#include <string>

namespace quell::testing {

// One mode, ω = 10 rad/s, ζ = 0.02, inputs d and u at the same point, output tip.
inline constexpr const char* kOneModePlant = R"({"A": [[0, 1], [-100, -0.4]], "B": [[0, 0],
  [1, 1]], "C": [[1, 0]], "D": [[0, 0]], "InputName": ["d", "u"], "OutputName": ["tip"],
  "InputGroup": {"disturbance": [1], "control": [2]}})";

// u = −5·p·(y − p·x) with x' = −p x + y, p = 100: a filtered velocity feedback (pole −100 rad/s:
// π/100 = 0.0314 s is the largest admissible Ts).
inline constexpr const char* kDampingController =
    R"({"A": -100, "B": 1, "C": 50000, "D": -500, "InputName": ["tip"], "OutputName": ["u"]})";

// A seeded uniform force in [−1, 1] held 10 samples, on the grid k·dt, k = 0 … samples − 1, as
// CSV "t,d".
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
