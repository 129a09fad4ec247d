// Direct form II transposed IIR/FIR filtering (Oppenheim & Schafer, "Discrete-Time Signal
// Processing", 3rd ed., section 6.5), as MATLAB's filter, and the steady state of a constant
// input (Likhterov & Kopeika, Opt. Eng. 42(6), 2003) used by filtfilt.
#include "quell/signal/filter.hpp"

#include <algorithm>
#include <cmath>

#include "filter_coefficients.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace detail {

NormalizedFilter normalized_filter(const Eigen::VectorXd& b, const Eigen::VectorXd& a) {
  require(b.size() > 0 && a.size() > 0, "filter: b and a: expected non-empty, got {} and {}",
          b.size(), a.size());
  require(b.allFinite() && a.allFinite(), "filter: b and a: a coefficient is not finite");
  require(a(0) != 0.0, "filter: a(0): expected ≠ 0, got 0");
  const Eigen::Index n = std::max(b.size(), a.size());
  NormalizedFilter f{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  f.b.head(b.size()) = b / a(0);
  f.a.head(a.size()) = a / a(0);
  return f;
}

// z(i) ← z(i + 1) + b(i + 1) x − a(i + 1) y per sample, y = b(0) x + z(0).
void filter_in_place(const NormalizedFilter& f, Eigen::Ref<Eigen::VectorXd> x,
                     Eigen::Ref<Eigen::VectorXd> z) {
  const Eigen::Index order = f.b.size() - 1;
  const double* b = f.b.data();
  const double* a = f.a.data();
  double* state = z.data();
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double input = x(k);
    const double output = b[0] * input + (order > 0 ? state[0] : 0.0);
    for (Eigen::Index i = 0; i + 1 < order; ++i)
      state[i] = state[i + 1] + b[i + 1] * input - a[i + 1] * output;
    if (order > 0) state[order - 1] = b[order] * input - a[order] * output;
    x(k) = output;
  }
  require<NumericalError>(x.allFinite(),
                          "filter: the output overflowed (a pole of 1/A(z) outside the unit "
                          "circle makes the filter unstable)");
}

Eigen::VectorXd steady_state(const NormalizedFilter& f) {
  const Eigen::Index order = f.b.size() - 1;
  const double gain = f.b.sum() / f.a.sum();
  Eigen::VectorXd zi = Eigen::VectorXd::Zero(order);
  if (!std::isfinite(gain)) return zi;  // Σa = 0: no steady state (Octave's fallback)
  double tail = 0.0;
  for (Eigen::Index i = order; i >= 1; --i) {
    tail += f.b(i) - gain * f.a(i);
    zi(i - 1) = tail;
  }
  return zi;
}

}  // namespace detail

FilterResult filter(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                    const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::VectorXd& zi) {
  const detail::NormalizedFilter f = detail::normalized_filter(b, a);
  require(x.allFinite(), "filter: the signal holds a non-finite sample");
  const Eigen::Index order = f.b.size() - 1;
  require(zi.size() == 0 || zi.size() == order,
          "filter: zi: expected {} entries (max(len a, len b) − 1) or none, got {}", order,
          zi.size());
  require(zi.allFinite(), "filter: zi holds a non-finite entry");
  FilterResult result{x, zi.size() == 0 ? Eigen::VectorXd::Zero(order) : zi};
  detail::filter_in_place(f, result.y, result.zf);
  return result;
}

Eigen::MatrixXd filter(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                       const Eigen::Ref<const Eigen::MatrixXd>& x) {
  const detail::NormalizedFilter f = detail::normalized_filter(b, a);
  require(x.allFinite(), "filter: the signal holds a non-finite sample");
  Eigen::MatrixXd y = x;
  Eigen::VectorXd z(f.b.size() - 1);
  for (Eigen::Index j = 0; j < y.cols(); ++j) {
    z.setZero();
    detail::filter_in_place(f, y.col(j), z);
  }
  return y;
}

Eigen::VectorXd filter_steady_state(const Eigen::VectorXd& b, const Eigen::VectorXd& a) {
  return detail::steady_state(detail::normalized_filter(b, a));
}

}  // namespace quell
