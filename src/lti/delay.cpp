// Time delays: the diagonal (n, n) Padé approximant of e^{−x} (Golub & Van Loan, "Matrix
// Computations", 4th ed., §9.3; as MATLAB pade), realized in controllable canonical form
// (Kailath, "Linear Systems", 1980, §2.1), and the exact discrete delay z^{−d} as a shift
// register.
#include "quell/lti/delay.hpp"

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

// A sample count T/Ts within this (relative) of a whole number is that number: T and Ts are
// usually decimal fractions (0.1, 1/148), whose quotient is off by a few ulps.
constexpr double kWholeSamples = 1e-9;
constexpr int kMaxPadeOrder = 10;

// c_k = (2n − k)! n! / ((2n)! k! (n − k)!), k = 0..n, by the ratio c_{k+1}/c_k.
Vector pade_coefficients(int n) {
  Vector c(n + 1);
  c[0] = 1.0;
  for (int k = 0; k < n; ++k) c[k + 1] = c[k] * double(n - k) / (double(2 * n - k) * (k + 1));
  return c;
}

// The same delay on each of `channels` signals (block diagonal).
StateSpace repeat(const StateSpace& single, Eigen::Index channels) {
  StateSpace all = single;
  for (Eigen::Index i = 1; i < channels; ++i) all = append(all, single);
  return all;
}

StateSpace channel_delay(const StateSpace& sys, double T, Eigen::Index channels,
                         const DelayOptions& options) {
  if (sys.is_discrete())
    return discrete_delay(delay_samples(T, sys.Ts(), options.rounding), sys.Ts(), channels);
  return repeat(pade(T, options.pade_order), channels);
}

}  // namespace

StateSpace pade(double T, int order) {
  require(std::isfinite(T) && T >= 0.0, "pade: the delay T must be finite and >= 0, found {}", T);
  require(order >= 1 && order <= kMaxPadeOrder, "pade: the order must be 1..{}, found {}",
          kMaxPadeOrder, order);
  if (T == 0.0) return StateSpace::gain(Matrix::Identity(1, 1));
  const int n = order;
  const Vector c = pade_coefficients(n);
  // Monic denominator in τ = sT/ρ: Σ a_k τ^k with a_k = (c_k/c_n) ρ^{k−n}; numerator
  // b_k = (−1)^k a_k (N(−x)).
  const double rho = std::pow(c[0] / c[n], 1.0 / n);
  Vector a(n), b(n);
  for (int k = 0; k < n; ++k) {
    a[k] = c[k] / c[n] * std::pow(rho, k - n);
    b[k] = (k % 2 == 0 ? 1.0 : -1.0) * a[k];
  }
  const double bn = n % 2 == 0 ? 1.0 : -1.0;
  Matrix A = Matrix::Zero(n, n);
  A.topRightCorner(n - 1, n - 1).setIdentity();
  A.row(n - 1) = -a.transpose();
  Matrix B = Matrix::Zero(n, 1);
  B(n - 1, 0) = 1.0;
  const Matrix C = (b - bn * a).transpose();
  // d/dt = (ρ/T) d/dτ.
  const double scale = rho / T;
  return StateSpace(scale * A, scale * B, C, Matrix::Constant(1, 1, bn));
}

Eigen::Index delay_samples(double T, double Ts, DelayRounding rounding) {
  require(std::isfinite(T) && T >= 0.0, "delay: T must be finite and >= 0, found {}", T);
  require(std::isfinite(Ts) && Ts > 0.0, "delay: the sample time must be finite and > 0, found {}",
          Ts);
  const double samples = T / Ts;
  const double nearest = std::round(samples);
  const bool whole = std::abs(samples - nearest) <= kWholeSamples * std::max(1.0, samples);
  if (whole) return Eigen::Index(nearest);
  require(rounding == DelayRounding::up,
          "delay: T = {} s is not a multiple of the sample time {} s (T/Ts = {}); use {} or {} s, "
          "or round up",
          T, Ts, samples, std::floor(samples) * Ts, std::ceil(samples) * Ts);
  return Eigen::Index(std::ceil(samples));
}

StateSpace discrete_delay(Eigen::Index d, double Ts, Eigen::Index channels) {
  require(d >= 0, "discrete_delay: the number of samples must be >= 0, found {}", d);
  require(channels >= 1, "discrete_delay: the number of channels must be >= 1, found {}", channels);
  require(std::isfinite(Ts) && Ts > 0.0,
          "discrete_delay: the sample time must be finite and > 0, found {}", Ts);
  if (d == 0) return StateSpace::gain(Matrix::Identity(channels, channels), Ts);
  // Per channel: x1[k+1] = u[k], x_{i+1}[k+1] = x_i[k], y[k] = x_d[k].
  Matrix A = Matrix::Zero(d, d);
  A.bottomLeftCorner(d - 1, d - 1).setIdentity();
  Matrix B = Matrix::Zero(d, 1);
  B(0, 0) = 1.0;
  Matrix C = Matrix::Zero(1, d);
  C(0, d - 1) = 1.0;
  return repeat(StateSpace(A, B, C, Matrix::Zero(1, 1), Ts), channels);
}

StateSpace delay_input(const StateSpace& sys, double T, const DelayOptions& options) {
  return series(channel_delay(sys, T, sys.nu(), options), sys).with_signals_of(sys);
}

StateSpace delay_output(const StateSpace& sys, double T, const DelayOptions& options) {
  return series(sys, channel_delay(sys, T, sys.ny(), options)).with_signals_of(sys);
}

}  // namespace quell
