// Seeded white noise: uniform as thesis Appendix F (MATLAB `-1 + 2*rand`) and Gaussian by the
// Box–Muller transform (G. E. P. Box, M. E. Muller, Ann. Math. Statist. 29(2), 610–611, 1958),
// both from std::mt19937_64 words turned into doubles by the 53-bit construction
// (S. Vigna, https://prng.di.unimi.it/, "Generating uniform doubles in the unit interval").
#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/vibration/excitation.hpp"

namespace quell {

namespace {

constexpr double two_to_minus_53 = 0x1.0p-53;

void require_level(double level, const char* what) {
  require(std::isfinite(level) && level >= 0.0, "excitation: {} must be finite and ≥ 0, got {}",
          what, level);
}

}  // namespace

double uniform_01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * two_to_minus_53;
}

TimeSeries uniform_noise(double amplitude, const SampleGrid& grid, std::uint64_t seed) {
  require_level(amplitude, "amplitude");
  Vector t = sample_times(grid);
  std::mt19937_64 engine(seed);
  Matrix x(t.size(), 1);
  for (Eigen::Index k = 0; k < t.size(); ++k)
    x(k, 0) = amplitude * (2.0 * uniform_01(engine) - 1.0);
  return TimeSeries(std::move(t), std::move(x), std::vector<std::string>{grid.name});
}

TimeSeries gaussian_noise(double sigma, const SampleGrid& grid, std::uint64_t seed) {
  require_level(sigma, "sigma");
  Vector t = sample_times(grid);
  std::mt19937_64 engine(seed);
  Matrix x(t.size(), 1);
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const double u1 = uniform_01(engine);
    const double u2 = uniform_01(engine);
    x(k, 0) = sigma * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  return TimeSeries(std::move(t), std::move(x), std::vector<std::string>{grid.name});
}

double white_noise_sigma(double psd, double fs) {
  require_level(psd, "the PSD level");
  require(std::isfinite(fs) && fs > 0.0, "excitation: fs must be > 0 Hz, got {}", fs);
  return std::sqrt(psd * fs / 2.0);
}

}  // namespace quell
