// The case the sweep tests and benchmarks run: the thesis's cantilever (examples/cantilever,
// Appendix K) with a 4-state BMDC model, an LQG controller verified on the full model and a short
// disturbance run; a few tens of ms per study, so a grid of tens of points runs in seconds.
#pragma once

#include <fmt/format.h>

#include <string>

#include "quell/sweep/run_sweep.hpp"
#include "quell_test/example_paths.hpp"

namespace quell::testing {

inline std::string small_case_text(double zeta = 0.02) {
  return fmt::format(R"(title: small sweep case
model:
  source: {}
  zeta: {}
  inputs: [u=rot_L6]
  outputs: [y=tip_disp]
reduction:
  method: matchdc
  order: 4
  rigid: auto
controller:
  type: lqg
  control_input: u
  q_output: 1.0e7
  r: 1
  qn: 1
  rn: 1.0e-10
disturbance:
  input: u
  signal: uniform
  amplitude: 10
  hold: 0.01
  dt: 5.0e-4
  duration: 0.2
  seed: 2026
vibration:
  fmin: 1
  fmax: 1000
  points: 50
)",
                     example("cantilever/cantilever_modes.csv").string(), zeta);
}

inline sweep::SweepCase small_case() { return {.text = small_case_text(), .source = "small.yaml"}; }

}  // namespace quell::testing
