// Brent's method for the maximum of a function on an interval: parabolic interpolation through
// the three best points, safeguarded by golden-section steps (R. P. Brent, Algorithms for
// Minimization without Derivatives, Prentice-Hall 1973, ch. 5), by Boost.Math's
// brent_find_minima. On a smooth peak it converges superlinearly (about 10–20 evaluations where
// golden section to the same accuracy takes 60); quell::golden_section_maximum stays the method
// for functions that are not smooth at their maximum (μ upper bounds).
#pragma once

#include <functional>

namespace quell {

struct BrentMaximum {
  double x, value;  // the best point evaluated and f(x)
};

// Maximizes f on [a, b] (a ≤ b, both finite). The interval is mapped onto [−1, 1] and searched
// to Boost's best accuracy for double (x to about 1.5e-8·(b − a)·(|t| + 1/4) of the maximizer,
// t its mapped position), so the value at a smooth maximum is exact to rounding; at most
// kBrentMaxIterations evaluations. For a unimodal f the result is within that accuracy of the
// maximizer; for any f it is the best of the points evaluated, so f(x) never exceeds max f on
// [a, b]. Throws InvalidArgument for a > b or a non-finite end.
inline constexpr int kBrentMaxIterations = 100;
BrentMaximum brent_maximum(const std::function<double(double)>& f, double a, double b);

}  // namespace quell
