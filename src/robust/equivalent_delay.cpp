// The delay a complex perturbation of the delay cover stands for at one frequency (Skogestad &
// Postlethwaite 2005, §7.4: e^{−jωθ} − 1 = W(jω)Δ on the cover's disc): e^{−jωθ} is on the unit
// circle, so the point nearest 1 + W(jω)Δ is (1 + WΔ)/|1 + WΔ|, and θ = −arg(1 + WΔ)/ω mod 2π/ω.
#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/robust/delay_cover.hpp"
#include "quell/robust/loop_delay.hpp"

namespace quell {

double equivalent_delay(double max_delay, double frequency, Complex Delta) {
  require(std::isfinite(frequency) && frequency >= 0.0,
          "equivalent_delay: the frequency is {} rad/s (expected finite and ≥ 0)", frequency);
  const StateSpace W = delay_cover(max_delay);  // checks max_delay
  if (frequency == 0.0) return 0.0;
  const Complex s(0.0, frequency);
  const Complex w = W.D()(0, 0) + W.C()(0, 0) * W.B()(0, 0) / (s - W.A()(0, 0));
  const double phase = -std::arg(1.0 + w * Delta);  // in [−π, π]
  const double turn = 2.0 * std::numbers::pi;
  return std::fmod(phase + turn, turn) / frequency;
}

}  // namespace quell
