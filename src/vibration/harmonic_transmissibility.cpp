// Harmonic displacement transmissibility of a model with an enforced base acceleration
// (thesis section 2.2, Fig. 2.5): T(ω) = ω²|G(jω)|, G the a_b → output frequency response.
#include <cmath>
#include <numbers>

#include "base_channel.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/vibration/transmissibility.hpp"

namespace quell {

namespace detail {

Vector displacement_ratio(const StateSpace& acceleration, const Vector& w) {
  const FrequencyResponse g = freqresp(acceleration, w);
  Vector ratio(w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k)
    ratio(k) = w(k) * w(k) * std::abs(g.response[static_cast<std::size_t>(k)](0, 0));
  return ratio;
}

}  // namespace detail

Vector logspace_hz(double fmin, double fmax, Eigen::Index n) {
  return logspace_frequencies(fmin, fmax, n);
}

TransmissibilityCurve harmonic_transmissibility(const StateSpace& sys, std::string_view base_input,
                                                std::string_view output, const Vector& f_hz) {
  const detail::BaseChannel channel = detail::base_channel(sys, base_input, output);
  for (Eigen::Index k = 0; k < f_hz.size(); ++k)
    require(std::isfinite(f_hz(k)) && f_hz(k) > 0.0,
            "harmonic transmissibility: frequency {} is {} Hz, expected > 0", k + 1, f_hz(k));
  const Vector w = 2.0 * std::numbers::pi * f_hz;
  return {f_hz, detail::displacement_ratio(channel.acceleration, w)};
}

}  // namespace quell
