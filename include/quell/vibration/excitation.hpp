// Excitation signals for base-motion studies (thesis section 2.2 and Appendix F): seeded white
// noise (uniform, as MATLAB's `-1 + 2*rand` scaled to ±amplitude, and Gaussian), a sine, a
// stepped sine and a swept sine (linear or logarithmic chirp). Every generator returns a
// one-channel TimeSeries on the grid t_k = k/fs, k = 0 … round(duration·fs) (MATLAB's
// 0:1/fs:duration; the thesis's 10 s at 100 Hz give 1001 samples).
//
//   const TimeSeries b = uniform_noise(0.01, {.fs = 100, .duration = 10});   // ±1 cm, App. F
//   const TimeSeries s = swept_sine(0.01, 0.1, 100, SweepLaw::logarithmic, {.fs = 1000});
//
// Reproducibility: the random generators draw from std::mt19937_64 (whose output sequence the
// C++ standard fixes) and turn its 64-bit words into numbers with the transforms written below,
// not with std::uniform_real_distribution / std::normal_distribution (whose output is
// implementation-defined). The uniform series is therefore bit-identical on every platform; the
// Gaussian one also goes through std::log and std::cos, so it is bit-identical wherever the math
// library rounds them alike, and within a few ulps elsewhere.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "quell/lti/time_series.hpp"

namespace quell {

// The seed used when none is given: std::mt19937_64::default_seed (5489).
inline constexpr std::uint64_t default_excitation_seed = std::mt19937_64::default_seed;

struct SampleGrid {
  double fs = 100.0;       // sample rate, Hz (> 0, finite)
  double duration = 10.0;  // s (≥ 0, finite); the last sample is at round(duration·fs)/fs
  std::string name = "u";  // the channel name of the series
};

// t_k = k/fs, k = 0 … round(duration·fs). Throws InvalidArgument naming fs or duration when
// fs ≤ 0, duration < 0, either is not finite, or the grid would exceed 10⁹ samples.
Vector sample_times(const SampleGrid& grid);

// U_k = (w_k >> 11)·2⁻⁵³ ∈ [0, 1) from consecutive words w_k of mt19937_64(seed): the 53-bit
// construction of a double in [0, 1) (Vigna, "xoshiro / xorshift" notes; as NumPy's
// random_sample). Exposed so tests and other generators share one transform.
double uniform_01(std::mt19937_64& engine);

// amplitude·(2U_k − 1): uniform white noise in [−amplitude, amplitude) (thesis Appendix F:
// `x = (-1 + 2.*rand(1, length(t)))*1e-2` is amplitude 0.01 m). Mean 0, variance amplitude²/3,
// one-sided PSD level amplitude²·2/(3 fs). Throws InvalidArgument for amplitude < 0 or not
// finite, and as sample_times.
TimeSeries uniform_noise(double amplitude, const SampleGrid& grid,
                         std::uint64_t seed = default_excitation_seed);

// σ·N_k, N_k standard normal by the Box–Muller transform (Box & Muller, Ann. Math. Stat. 29,
// 1958): N = √(−2 ln(1 − U₁))·cos(2π U₂) from two consecutive uniforms (1 − U₁ ∈ (0, 1], so
// the logarithm is finite). Throws InvalidArgument for σ < 0 or not finite.
TimeSeries gaussian_noise(double sigma, const SampleGrid& grid,
                          std::uint64_t seed = default_excitation_seed);

// The σ of sampled white noise whose one-sided PSD is `psd` (units²/Hz) up to the Nyquist
// frequency: σ² = psd·fs/2. Throws InvalidArgument for psd < 0 or fs ≤ 0.
double white_noise_sigma(double psd, double fs);

// amplitude·sin(2π f t + phase). Throws InvalidArgument for f < 0, a non-finite argument.
TimeSeries sine(double amplitude, double frequency, const SampleGrid& grid, double phase = 0.0);

// A stepped sine: amplitude·sin(θ(t)) dwelling `dwell` seconds at each frequency in turn, the
// phase θ continuous across the steps (θ' = 2π f_i on step i), so the displacement never jumps.
// The duration is dwell × frequencies (grid.duration is ignored). Throws InvalidArgument for an
// empty list, a negative or non-finite frequency, dwell ≤ 0.
TimeSeries stepped_sine(double amplitude, const std::vector<double>& frequencies, double dwell,
                        const SampleGrid& grid);

enum class SweepLaw { linear, logarithmic };

// A swept sine amplitude·sin(θ(t)) from f0 at t = 0 to f1 at t = T = grid.duration, with the
// instantaneous frequency θ'/(2π) = f(t):
//   linear:      f(t) = f0 + (f1 − f0) t/T,  θ(t) = 2π (f0 t + (f1 − f0) t²/(2T));
//   logarithmic: f(t) = f0 (f1/f0)^(t/T),    θ(t) = 2π f0 T ((f1/f0)^(t/T) − 1)/ln(f1/f0)
// (scipy.signal.chirp's 'linear' and 'logarithmic' phases, with sin instead of cos so the
// motion starts at 0). Throws InvalidArgument for f0, f1 negative or not finite, T = 0, and for
// the logarithmic law f0 = 0, f1 = 0 or f0 = f1 (use sine).
TimeSeries swept_sine(double amplitude, double f0, double f1, SweepLaw law, const SampleGrid& grid);

// "linear" | "log" | "logarithmic" (InvalidArgument naming the valid names otherwise).
SweepLaw parse_sweep_law(const std::string& name);

}  // namespace quell
