// Golden-section search for the maximum of a unimodal function on an interval (Kiefer, "Sequential
// minimax search for a maximum", Proc. AMS 4, 1953; Press et al., Numerical Recipes, 3rd ed.,
// §10.2).
#pragma once

#include <cmath>

namespace quell {

struct GoldenSectionMaximum {
  double x, value;  // the best point evaluated and f(x)
};

// Maximizes f on [a, b] (a ≤ b, finite) by golden-section search until the bracket is shorter
// than `xtol`·max(|a|, |b|) (at most 200 steps: the bracket shrinks by 0.618 per step). For a
// unimodal f the result is within the final bracket of the maximizer; for any f it is the best
// of the points evaluated, so f(x) never exceeds max f on [a, b]. f is called about
// log(1/xtol)/0.21 times.
template <class F>
GoldenSectionMaximum golden_section_maximum(F&& f, double a, double b, double xtol) {
  constexpr double kInvPhi = 0.6180339887498949;  // (√5 − 1)/2
  constexpr int kMaxSteps = 200;
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = f(c), fd = f(d);
  const double scale = std::max(std::abs(a), std::abs(b));
  for (int step = 0; step < kMaxSteps && b - a > xtol * scale; ++step) {
    if (fc >= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - kInvPhi * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kInvPhi * (b - a);
      fd = f(d);
    }
  }
  return fc >= fd ? GoldenSectionMaximum{c, fc} : GoldenSectionMaximum{d, fd};
}

}  // namespace quell
