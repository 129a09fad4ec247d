// Road and terrain roughness of ISO 8608 ("Mechanical vibration — Road surface profiles —
// Reporting of measured data", ISO 8608:1995, Table 1; unchanged in ISO 8608:2016): the
// displacement PSD of the profile over the spatial frequency n [cycles/m] is
//
//   Gd(n) = Gd(n0)·(n/n0)^(−w),   n0 = 0.1 cycles/m,  w = 2 (the standard's waviness),
//
// and the classes A–H differ by Gd(n0). The standard gives for each class a range whose bounds
// are ×/÷ 2 around a geometric mean, the mean quadrupling from class to class; quell uses the
// geometric means (×10⁻⁶ m³):
//
//   class   A    B    C     D      E      F       G       H
//   Gd(n0)  16   64   256   1024   4096   16384   65536   262144
//
// (the class bounds are 8·4^k and 32·4^k for class k = 0 (A) … 7 (H); the values are those
// widely reprinted from ISO 8608 Table 1 — the standard's own text was not at hand). The
// standard classifies over 0.011 ≤ n ≤ 2.83 cycles/m (wavelengths 0.35 m … 91 m): the default
// band here.
//
// A vehicle at speed v [m/s] sees the temporal frequency f = v·n [Hz] and the one-sided PSD
// Gd(f) = Gd(n)/v [m²/Hz] (the same power: Gd(f) df = Gd(n) dn).
//
//   const TimeSeries zb = iso8608_profile({.road_class = RoadClass::C, .speed = 10},
//                                         {.fs = 200, .duration = 60, .name = "zb"});
#pragma once

#include <cstdint>
#include <string_view>

#include "quell/lti/time_series.hpp"
#include "quell/vibration/excitation.hpp"

namespace quell {

enum class RoadClass { A, B, C, D, E, F, G, H };

// "A" … "H" (either case). Throws InvalidArgument naming the text and the valid classes.
RoadClass parse_road_class(std::string_view text);
char to_char(RoadClass road_class);

// Gd(n0) of the class, m³ (the geometric mean of the table above).
double iso8608_gd0(RoadClass road_class);

inline constexpr double iso8608_n0 = 0.1;  // reference spatial frequency, cycles/m

struct Iso8608Options {
  RoadClass road_class = RoadClass::C;
  double speed = 10.0;   // vehicle speed v, m/s (> 0)
  double n_min = 0.011;  // spatial band, cycles/m: 0 < n_min < n_max
  double n_max = 2.83;
  double waviness = 2.0;  // w (ISO 8608: 2), > 0
  // Also return the profile's exact time derivatives as channels NAME_vel [m/s] and NAME_acc
  // [m/s²] (for a model whose base input is an acceleration, as quell's `base(uy)`).
  bool derivatives = false;
};

// Gd(n) = Gd(n0)(n/n0)^(−w) in m³ (n > 0; InvalidArgument otherwise).
double iso8608_psd(const Iso8608Options& options, double n);

// ∫ Gd(n) dn over [n_min, n_max] in m² (closed form), the variance of the profile.
double iso8608_variance(const Iso8608Options& options);

// A profile with the class's PSD over the band, as a time history under the vehicle: the
// random-phase sum of cosines of S. O. Rice (Bell Syst. Tech. J. 23(3), 282–332, 1944), the
// usual way to synthesize ISO 8608 profiles,
//
//   z(t_j) = Σ_k A_k cos(2π f_k t_j + φ_k),   f_k = k·fs/N,  k = 1 … ⌊(N − 1)/2⌋,
//
// on the DFT grid of the N samples (so the sum is one inverse real FFT, FFTW, and periodic over
// N/fs), with A_k²/2 = ∫ Gd(n) dn over the part of bin k, [f_k ∓ fs/(2N)]/v, inside the band:
// the profile's variance (its mean square over the N samples) equals iso8608_variance exactly,
// up to rounding. The phases φ_k = 2π U, one uniform_01 draw of mt19937_64(seed) per bin that
// meets the band, in ascending frequency. The derivatives multiply each term by (j2πf_k)^p.
// Throws InvalidArgument naming the option for speed ≤ 0, a band not 0 < n_min < n_max, w ≤ 0,
// a band outside what the record resolves (v·n_min below fs/(2N): lengthen the duration; v·n_max
// above the last bin, about the Nyquist frequency fs/2: raise fs), and as sample_times.
TimeSeries iso8608_profile(const Iso8608Options& options, const SampleGrid& grid,
                           std::uint64_t seed = default_excitation_seed);

}  // namespace quell
