// The default time grid of impulse/step/initial, after the rule of MATLAB's and Octave's control
// package (__sim_horizon__): the step resolves the fastest pole, the horizon lets the slowest
// settle, and a capped grid is shortened rather than coarsened (so the fastest mode never aliases).
//
// With the poles λᵢ (for a discrete model sᵢ = log(zᵢ)/Ts, poles at z = 0 left out) and poles
// below tol = 1e-10·max|λ| treated as integrators and left out:
//   step     h = π/(10·max|λᵢ|)                      (20 samples per period of the fastest mode);
//            Ts for a discrete model.
//   horizon  T = max over the remaining poles of 7/|Re λᵢ| (decay or growth by e⁷ ≈ 1100), or of
//            ten periods 20π/|Im λᵢ| for a pole on the imaginary axis (|Re λᵢ| ≤ tol).
//   samples  N = ⌈T/h⌉ + 1, at least 100 for a continuous model (h shrinks to T/99), at most
//            max_points (T shrinks to h·(max_points − 1)).
// A model without such poles (static, or integrators only) gets T = 10 s.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/linalg/eigenvalues.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

constexpr double kZeroPoleRtol = 1e-10;       // poles this small relative to the largest are zero
constexpr double kSettleTimeConstants = 7.0;  // e^{-7} ≈ 0.1 %: settled
constexpr double kMarginalPeriods = 10.0;
constexpr double kDefaultHorizon = 10.0;  // s, without informative poles
constexpr Index kMinContinuousPoints = 100;

// The poles as continuous-time (s-plane) values; discrete poles at z = 0 are dropped.
ComplexVector s_plane_poles(const StateSpace& sys) {
  if (sys.nx() == 0) return ComplexVector();
  const ComplexVector poles = eigenvalues(sys.A(), "default_time_grid", "A");
  if (!sys.is_discrete()) return poles;
  ComplexVector s(poles.size());
  Index count = 0;
  for (const Complex& z : poles)
    if (std::abs(z) > 0.0) s(count++) = std::log(z) / sys.Ts();
  return s.head(count);
}

struct Scales {
  double fastest = 0.0;  // max |λ|
  double horizon = 0.0;  // T, 0 when no pole gives one
};

Scales pole_scales(const ComplexVector& poles) {
  Scales scales;
  for (const Complex& p : poles) scales.fastest = std::max(scales.fastest, std::abs(p));
  const double tol = kZeroPoleRtol * scales.fastest;
  for (const Complex& p : poles) {
    if (std::abs(p) <= tol) continue;
    const double sigma = std::abs(p.real());
    const double tau = sigma > tol ? kSettleTimeConstants / sigma
                                   : kMarginalPeriods * 2.0 * std::numbers::pi / std::abs(p.imag());
    scales.horizon = std::max(scales.horizon, tau);
  }
  return scales;
}

}  // namespace

Vector default_time_grid(const StateSpace& sys, Index max_points) {
  require(max_points >= 2, "default_time_grid: max_points must be at least 2, got {}", max_points);
  const Scales scales = pole_scales(s_plane_poles(sys));
  const double T = scales.horizon > 0.0 ? scales.horizon : kDefaultHorizon;
  double h = sys.Ts();
  if (!sys.is_discrete())
    h = scales.fastest > 0.0 ? std::numbers::pi / (10.0 * scales.fastest) : T / 1000.0;
  Index N = static_cast<Index>(std::ceil(T / h)) + 1;
  if (!sys.is_discrete() && N < kMinContinuousPoints) {
    N = kMinContinuousPoints;
    h = T / static_cast<double>(N - 1);
  }
  N = std::min(N, max_points);
  return Vector::LinSpaced(N, 0.0, h * static_cast<double>(N - 1));
}

}  // namespace quell
