// Frequency response on a grid: G(s) = C (sI − A)⁻¹ B + D at s = jω (continuous) or
// s = e^{jωTs} (discrete): for a modal (block-diagonal) A in residue form, O(n·p·m) per
// frequency (quell::ModalFrequencyResponse); otherwise one Hessenberg reduction for the whole
// grid (SLICOT TB05AD through quell::HessenbergFrequencyResponse; Laub 1986). Default grid as
// MATLAB's bode.
#include "quell/analysis/freqresp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quell/analysis/modal_frequency_response.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/hessenberg_frequency_response.hpp"

namespace quell {
namespace {

Complex evaluation_point(const StateSpace& sys, double w) {
  if (sys.is_discrete()) return std::polar(1.0, w * sys.Ts());
  return {0.0, w};
}

void require_frequencies(const Vector& w) {
  for (Eigen::Index k = 0; k < w.size(); ++k)
    require(std::isfinite(w(k)) && w(k) >= 0.0,
            "freqresp: frequency w({}) must be finite and >= 0 rad/s, got {}", k + 1, w(k));
}

// Natural frequency of a pole, rad/s: |λ| (continuous) or |log λ|/Ts (discrete); 0 for poles at
// s = 0 (z = 1) and for z = 0.
double natural_frequency(Complex pole, double Ts) {
  if (Ts == 0.0) return std::abs(pole);
  return pole == Complex(0.0, 0.0) ? 0.0 : std::abs(std::log(pole)) / Ts;
}

NumericalError pole_at(Eigen::Index k, double w, const NumericalError& error) {
  return NumericalError(fmt::format(
      "freqresp: frequency w({}) = {} rad/s is a pole of the model: {}", k + 1, w, error.what()));
}

// General A: one Hessenberg reduction, O(n²·(m + p)) per frequency.
FrequencyResponse hessenberg_freqresp(const StateSpace& sys, const Vector& w) {
  const HessenbergFrequencyResponse response(sys.A(), sys.B(), sys.C());
  FrequencyResponse result{w, {}};
  result.response.reserve(static_cast<std::size_t>(w.size()));
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    try {
      result.response.push_back(response(evaluation_point(sys, w(k))) + sys.D());
    } catch (const NumericalError& error) {
      throw pole_at(k, w(k), error);
    }
  }
  return result;
}

// Modal A: the residue form, O(n·p·m) per frequency, the whole grid in two matrix products.
FrequencyResponse modal_freqresp(const StateSpace& sys, const ModalFrequencyResponse& response,
                                 const Vector& w) {
  ComplexVector points(w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k) points(k) = evaluation_point(sys, w(k));
  ComplexMatrix g;
  try {
    g = response.evaluate(points);
  } catch (const NumericalError&) {  // name the first pole on the grid as the general path does
    for (Eigen::Index k = 0; k < w.size(); ++k) {
      try {
        static_cast<void>(response(points(k)));
      } catch (const NumericalError& error) {
        throw pole_at(k, w(k), error);
      }
    }
    throw;
  }
  FrequencyResponse result{w, {}};
  result.response.reserve(static_cast<std::size_t>(w.size()));
  for (Eigen::Index k = 0; k < w.size(); ++k)
    result.response.push_back(g.col(k).reshaped(sys.ny(), sys.nu()));
  return result;
}

}  // namespace

FrequencyResponse freqresp(const StateSpace& sys, const Vector& w) {
  require_frequencies(w);
  if (sys.nx() > 0)
    if (const std::optional<ModalFrequencyResponse> modal = ModalFrequencyResponse::of(sys))
      return modal_freqresp(sys, *modal, w);
  return hessenberg_freqresp(sys, w);
}

Vector logspace_frequencies(double wmin, double wmax, Eigen::Index points) {
  require(std::isfinite(wmin) && std::isfinite(wmax) && wmin > 0.0 && wmax >= wmin,
          "logspace_frequencies: expected finite 0 < wmin <= wmax, got wmin = {}, wmax = {}", wmin,
          wmax);
  require(points >= 1, "logspace_frequencies: points must be >= 1, got {}", points);
  if (points == 1) return Vector::Constant(1, wmin);
  Vector w = Vector::LinSpaced(points, std::log10(wmin), std::log10(wmax));
  w = w.unaryExpr([](double e) { return std::pow(10.0, e); });
  w(0) = wmin;  // exact end points, not 10^log10(·)
  w(points - 1) = wmax;
  return w;
}

Vector default_frequencies(const StateSpace& sys, Eigen::Index points) {
  double slowest = 1.0, fastest = 1.0;  // rad/s, when there is no nonzero pole
  bool found = false;
  const ComplexVector p = poles(sys);
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double wn = natural_frequency(p(i), sys.Ts());
    if (!(wn > 0.0)) continue;
    slowest = found ? std::min(slowest, wn) : wn;
    fastest = found ? std::max(fastest, wn) : wn;
    found = true;
  }
  double wmin = std::pow(10.0, std::floor(std::log10(slowest)) - 2.0);
  double wmax = std::pow(10.0, std::ceil(std::log10(fastest)) + 2.0);
  if (sys.is_discrete()) {
    wmax = std::min(wmax, std::numbers::pi / sys.Ts());
    wmin = std::min(wmin, wmax / 1e3);
  }
  return logspace_frequencies(wmin, wmax, points);
}

}  // namespace quell
