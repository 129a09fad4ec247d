// An unknown loop delay of at most τ at chosen plant inputs, as multiplicative input uncertainty
// u_plant = (1 + W(s)·Δ) u with W = delay_cover(τ), Δ a complex 1×1 block per input (Skogestad &
// Postlethwaite, "Multivariable Feedback Control", 2nd ed. 2005, §7.4: a neglected delay as
// multiplicative uncertainty; MATLAB's ultidyn is the dynamic block). Each input has its own
// block (Δ = diag(Δ₁, …, Δₘ), not one full m×m block): a delay acts on each channel alone and
// never couples two inputs, so a full block would cover perturbations no delay can make.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "quell/linalg/types.hpp"

namespace quell {

struct LoopDelay {
  std::string name;                  // "delay"
  double max_delay = 0.0;            // τ (s): every delay θ ∈ [0, τ] is covered
  std::vector<Eigen::Index> inputs;  // 0-based plant inputs (after Δ's channels), distinct
};

// The delay θ whose e^{−jωθ} − 1 is nearest to W(jω)·Delta (W = delay_cover(max_delay)): the
// delay that a destabilizing or worst complex Δ stands for at frequency ω (rad/s); θ is the
// least such delay in [0, 2π/ω) (0 at ω = 0, where W = 0). Throws InvalidArgument unless
// max_delay > 0 and ω ≥ 0 are finite.
double equivalent_delay(double max_delay, double frequency, Complex Delta);

}  // namespace quell
