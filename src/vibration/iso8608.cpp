// ISO 8608 road profiles (ISO 8608:1995 Table 1, Gd(n) = Gd(n0)(n/n0)^−w) as a time history by
// the random-phase sum of cosines of S. O. Rice (Bell Syst. Tech. J. 23(3), 1944), evaluated on
// the DFT grid by one inverse real FFT (quell::ifft_symmetric).
#include "quell/vibration/iso8608.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/base/numbers.hpp"
#include "quell/signal/fft.hpp"

namespace quell {

namespace {

// Geometric means of ISO 8608 Table 1, 10⁻⁶ m³: 16·4^k for class k.
constexpr std::array<double, 8> gd0_micro{16, 64, 256, 1024, 4096, 16384, 65536, 262144};

void check(const Iso8608Options& o) {
  require(std::isfinite(o.speed) && o.speed > 0.0, "ISO 8608: speed must be > 0 m/s, got {}",
          o.speed);
  require(std::isfinite(o.n_min) && std::isfinite(o.n_max) && o.n_min > 0.0 && o.n_min < o.n_max,
          "ISO 8608: the band must be 0 < n_min < n_max cycles/m, got n_min = {}, n_max = {}",
          o.n_min, o.n_max);
  require(std::isfinite(o.waviness) && o.waviness > 0.0,
          "ISO 8608: the waviness w must be > 0, got {}", o.waviness);
}

// ∫ Gd(n) dn over [a, b] (a < b inside the band): Gd(n0) n0^w [n^(1−w)/(1−w)] or, for w = 1,
// Gd(n0) n0 ln(b/a). Written with (n/n0) so that n0^w never over- or underflows.
double band_power(const Iso8608Options& o, double a, double b) {
  const double gd0 = iso8608_gd0(o.road_class);
  if (o.waviness == 1.0) return gd0 * iso8608_n0 * std::log(b / a);
  const double e = 1.0 - o.waviness;
  return gd0 * iso8608_n0 * (std::pow(b / iso8608_n0, e) - std::pow(a / iso8608_n0, e)) / e;
}

// The half spectrum X_k = A_k e^{iφ_k}/2, k = 0 … N/2, of the profile: bin k carries the band
// power of [f_k ∓ Δf/2] (in n: /v).
std::vector<std::complex<double>> profile_spectrum(const Iso8608Options& o, Eigen::Index n,
                                                   double fs, std::uint64_t seed) {
  const double df = fs / static_cast<double>(n);
  const Eigen::Index last_bin = (n - 1) / 2;
  const double f_low = o.speed * o.n_min, f_high = o.speed * o.n_max;
  require(f_low >= df / 2.0,
          "ISO 8608: the record of {} samples at {} Hz resolves {} Hz, above the band's lowest "
          "frequency v·n_min = {} Hz: lengthen the duration to at least {} s or raise n_min",
          n, fs, df / 2.0, f_low, 1.0 / (2.0 * f_low));
  require(f_high <= (static_cast<double>(last_bin) + 0.5) * df,
          "ISO 8608: the band's highest frequency v·n_max = {} Hz exceeds the Nyquist frequency "
          "fs/2 = {} Hz: raise fs above {} Hz or lower n_max",
          f_high, fs / 2.0, 2.0 * f_high);
  std::vector<std::complex<double>> half(static_cast<std::size_t>(n / 2 + 1));
  std::mt19937_64 engine(seed);
  // Only the bins that meet the band: k·df ± df/2 overlaps [f_low, f_high].
  const auto first = static_cast<Eigen::Index>(std::floor(f_low / df + 0.5));
  const auto last = std::min(static_cast<Eigen::Index>(std::ceil(f_high / df - 0.5)), last_bin);
  for (Eigen::Index k = std::max<Eigen::Index>(first, 1); k <= last; ++k) {
    const double fk = df * static_cast<double>(k);
    const double a = std::max(fk - df / 2.0, f_low), b = std::min(fk + df / 2.0, f_high);
    if (a >= b) continue;
    const double amplitude = std::sqrt(2.0 * band_power(o, a / o.speed, b / o.speed));
    half[static_cast<std::size_t>(k)] = std::polar(amplitude / 2.0, two_pi * uniform_01(engine));
  }
  return half;
}

}  // namespace

RoadClass parse_road_class(std::string_view text) {
  if (text.size() == 1) {
    const int c = std::toupper(static_cast<unsigned char>(text[0]));
    if (c >= 'A' && c <= 'H') return static_cast<RoadClass>(c - 'A');
  }
  throw InvalidArgument(
      fmt::format("ISO 8608: unknown road class '{}' (valid: A, B, C, D, E, F, G, H)", text));
}

char to_char(RoadClass road_class) { return static_cast<char>('A' + static_cast<int>(road_class)); }

double iso8608_gd0(RoadClass road_class) {
  return gd0_micro.at(static_cast<std::size_t>(road_class)) * 1e-6;
}

double iso8608_psd(const Iso8608Options& options, double n) {
  require(std::isfinite(n) && n > 0.0, "ISO 8608: spatial frequency must be > 0, got {}", n);
  return iso8608_gd0(options.road_class) * std::pow(n / iso8608_n0, -options.waviness);
}

double iso8608_variance(const Iso8608Options& options) {
  check(options);
  return band_power(options, options.n_min, options.n_max);
}

TimeSeries iso8608_profile(const Iso8608Options& options, const SampleGrid& grid,
                           std::uint64_t seed) {
  check(options);
  Vector t = sample_times(grid);
  const Eigen::Index n = t.size();
  const std::vector<std::complex<double>> half = profile_spectrum(options, n, grid.fs, seed);
  const int orders = options.derivatives ? 3 : 1;
  Matrix x(n, orders);
  const double dw = two_pi * grid.fs / static_cast<double>(n);
  for (int p = 0; p < orders; ++p) {
    // The p-th derivative: each term times (j2πf_k)^p; the sum of cosines is n·ifft.
    Eigen::VectorXcd spectrum(static_cast<Eigen::Index>(half.size()));
    for (std::size_t k = 0; k < half.size(); ++k) {
      const std::complex<double> jw(0.0, dw * static_cast<double>(k));
      std::complex<double> term = half[k];
      for (int q = 0; q < p; ++q) term *= jw;
      spectrum(static_cast<Eigen::Index>(k)) = term;
    }
    x.col(p) = static_cast<double>(n) * ifft_symmetric(spectrum, n);
  }
  std::vector<std::string> names{grid.name};
  if (options.derivatives) {
    names.push_back(grid.name + "_vel");
    names.push_back(grid.name + "_acc");
  }
  return TimeSeries(std::move(t), std::move(x), std::move(names));
}

}  // namespace quell
