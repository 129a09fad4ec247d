// Peaks of transmissibility curves as thesis Table 2.3: prominent local maxima of a sampled curve
// (topographic prominence, as scipy.signal.peak_prominences), and the exact resonance peaks of a
// model's harmonic curve located by zooming grids around its poles.
#include "quell/vibration/transmissibility_peaks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base_channel.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/base/numbers.hpp"

namespace quell {

namespace {

constexpr Eigen::Index zoom_points = 21;    // per pass; the best point ± 1 step is kept: ×10
constexpr int zoom_passes = 12;             // 10⁻¹² of the bracket, below rounding of ω
constexpr Eigen::Index saddle_points = 64;  // between neighbouring peaks
constexpr double bracket_halfwidths = 5.0;  // ± 5|Re λ|: the half-power band is ± |Re λ|
constexpr double same_peak_rtol = 1e-9;     // far below any resolvable peak separation (ζ)

double db(double magnitude) { return 20.0 * std::log10(magnitude); }

// 20 log10(peak / max(left, right)); +∞ when both minima are 0.
double prominence_db(double peak, double left, double right) {
  const double saddle = std::max(left, right);
  return saddle > 0.0 ? db(peak / saddle) : std::numeric_limits<double>::infinity();
}

std::vector<TransmissibilityPeak> select(std::vector<TransmissibilityPeak> peaks,
                                         std::size_t max_peaks) {
  if (max_peaks > 0 && peaks.size() > max_peaks) {
    std::sort(peaks.begin(), peaks.end(),
              [](const auto& a, const auto& b) { return a.magnitude > b.magnitude; });
    peaks.resize(max_peaks);
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const auto& a, const auto& b) { return a.f_hz < b.f_hz; });
  return peaks;
}

struct Bracket {
  double lo, hi;
  bool edge = false;  // the maximum sits on an end of the original bracket
};

// Maximizes T on every bracket at once: each pass evaluates zoom_points per bracket in one
// freqresp call and keeps the best point's neighbourhood.
std::vector<Bracket> zoom_maxima(const StateSpace& g, std::vector<Bracket> brackets) {
  const auto count = static_cast<Eigen::Index>(brackets.size());
  for (int pass = 0; pass < zoom_passes; ++pass) {
    Vector w(count * zoom_points);
    for (Eigen::Index i = 0; i < count; ++i) {
      const Bracket& b = brackets[static_cast<std::size_t>(i)];
      w.segment(i * zoom_points, zoom_points) = Vector::LinSpaced(zoom_points, b.lo, b.hi);
    }
    const Vector t = detail::displacement_ratio(g, w);
    for (Eigen::Index i = 0; i < count; ++i) {
      Eigen::Index best = 0;
      t.segment(i * zoom_points, zoom_points).maxCoeff(&best);
      Bracket& b = brackets[static_cast<std::size_t>(i)];
      if (pass == 0) b.edge = best == 0 || best == zoom_points - 1;
      const Eigen::Index lo = std::max<Eigen::Index>(best - 1, 0);
      const Eigen::Index hi = std::min<Eigen::Index>(best + 1, zoom_points - 1);
      b = {w(i * zoom_points + lo), w(i * zoom_points + hi), b.edge};
    }
  }
  return brackets;
}

// The minimum of T on a log grid from w0 to w1 (rad/s).
double saddle(const StateSpace& g, double w0, double w1) {
  return detail::displacement_ratio(g, logspace_frequencies(w0, w1, saddle_points)).minCoeff();
}

}  // namespace

std::vector<TransmissibilityPeak> curve_peaks(const Vector& f_hz, const Vector& magnitude,
                                              const TransmissibilityPeakOptions& options) {
  const Eigen::Index n = f_hz.size();
  require(magnitude.size() == n, "peaks: {} frequencies but {} magnitudes", n, magnitude.size());
  require(n >= 3, "peaks: expected at least 3 points, got {}", n);
  require(f_hz.allFinite() && magnitude.allFinite() && magnitude.minCoeff() >= 0.0,
          "peaks: frequencies and magnitudes must be finite, magnitudes ≥ 0");
  for (Eigen::Index k = 1; k < n; ++k)
    require(f_hz(k) > f_hz(k - 1), "peaks: frequencies must increase; f[{}] = {} after {}", k,
            f_hz(k), f_hz(k - 1));
  std::vector<TransmissibilityPeak> peaks;
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const double m = magnitude(k);
    if (!(m > magnitude(k - 1) && m >= magnitude(k + 1))) continue;
    // Walk out until the curve rises above the peak; the lowest point on the way is the saddle.
    double left = m, right = m;
    for (Eigen::Index i = k - 1; i >= 0 && magnitude(i) <= m; --i)
      left = std::min(left, magnitude(i));
    for (Eigen::Index i = k + 1; i < n && magnitude(i) <= m; ++i)
      right = std::min(right, magnitude(i));
    if (prominence_db(m, left, right) >= options.min_prominence_db)
      peaks.push_back({f_hz(k), m, db(m)});
  }
  return select(std::move(peaks), options.max_peaks);
}

std::vector<TransmissibilityPeak> harmonic_peaks(const StateSpace& sys, std::string_view base_input,
                                                 std::string_view output, double fmin, double fmax,
                                                 const TransmissibilityPeakOptions& options) {
  require(std::isfinite(fmin) && std::isfinite(fmax) && fmin > 0.0 && fmin < fmax,
          "harmonic peaks: expected 0 < fmin < fmax Hz, got fmin = {}, fmax = {}", fmin, fmax);
  const StateSpace g = detail::base_channel(sys, base_input, output).acceleration;
  const double wmin = two_pi * fmin, wmax = two_pi * fmax;
  std::vector<Bracket> brackets;
  for (const Complex& lambda : poles(g)) {
    const double wn = std::abs(lambda), sigma = std::abs(lambda.real());
    if (lambda.imag() <= 0.0 || wn < wmin || wn > wmax) continue;
    brackets.push_back({std::max(wn - bracket_halfwidths * sigma, wmin),
                        std::min(wn + bracket_halfwidths * sigma, wmax)});
  }
  if (brackets.empty()) return {};
  std::vector<double> w;
  for (const Bracket& b : zoom_maxima(g, brackets))
    if (!b.edge) w.push_back((b.lo + b.hi) / 2.0);
  std::sort(w.begin(), w.end());
  // Overlapping brackets of close modes may climb to the same peak.
  w.erase(std::unique(w.begin(), w.end(),
                      [](double a, double b) { return b - a <= same_peak_rtol * b; }),
          w.end());
  if (w.empty()) return {};
  const Vector wv = Eigen::Map<const Vector>(w.data(), static_cast<Eigen::Index>(w.size()));
  const Vector t = detail::displacement_ratio(g, wv);
  std::vector<TransmissibilityPeak> peaks;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double left = saddle(g, k == 0 ? wmin : w[k - 1], w[k]);
    const double right = saddle(g, w[k], k + 1 == w.size() ? wmax : w[k + 1]);
    const double m = t(static_cast<Eigen::Index>(k));
    if (prominence_db(m, left, right) >= options.min_prominence_db)
      peaks.push_back({w[k] / two_pi, m, db(m)});
  }
  return select(std::move(peaks), options.max_peaks);
}

}  // namespace quell
