// Generalized cosine windows w(k) = Σ_m (−1)^m a_m cos(2πmk/D) (F. J. Harris, Proc. IEEE 66(1),
// 1978, sections 4.C–4.E), D = n − 1 (symmetric) or n (periodic), as MATLAB's hamming, hann,
// blackman and scipy.signal.get_window.
#include "quell/signal/window.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"

namespace quell {
namespace {

// Coefficients a_0, a_1, a_2 of the cosine sum.
std::array<double, 3> cosine_coefficients(WindowType type) {
  switch (type) {
    case WindowType::hamming:
      return {0.54, 0.46, 0.0};
    case WindowType::hann:
      return {0.5, 0.5, 0.0};
    case WindowType::blackman:
      return {0.42, 0.5, 0.08};
    case WindowType::rectangular:
      break;
  }
  return {1.0, 0.0, 0.0};
}

// The symmetric window of n ≥ 2 points: the first half computed, the second mirrored.
Eigen::VectorXd symmetric_cosine_window(const std::array<double, 3>& a, Eigen::Index n) {
  Eigen::VectorXd w(n);
  const double step = 2.0 * std::numbers::pi / static_cast<double>(n - 1);
  for (Eigen::Index k = 0; k < (n + 1) / 2; ++k) {
    const double x = step * static_cast<double>(k);
    w(k) = a[0] - a[1] * std::cos(x) + a[2] * std::cos(2.0 * x);
    w(n - 1 - k) = w(k);
  }
  return w;
}

}  // namespace

Eigen::VectorXd window(WindowType type, Eigen::Index n, WindowSymmetry symmetry) {
  require(n >= 1, "window length: expected ≥ 1, got {}", n);
  if (n == 1) return Eigen::VectorXd::Ones(1);
  const std::array<double, 3> a = cosine_coefficients(type);
  if (symmetry == WindowSymmetry::symmetric) return symmetric_cosine_window(a, n);
  return symmetric_cosine_window(a, n + 1).head(n);
}

WindowType parse_window_type(const std::string& name) {
  if (name == "hamming") return WindowType::hamming;
  if (name == "hann") return WindowType::hann;
  if (name == "rect") return WindowType::rectangular;
  if (name == "blackman") return WindowType::blackman;
  throw InvalidArgument(
      fmt::format("window: expected hamming, hann, rect or blackman, got '{}'", name));
}

}  // namespace quell
