// The first-order float32 rounding bound of float32_error_bound.hpp (Higham 2002, §3.1; Gevers &
// Li 1993, ch. 3): ℓ1 sums of the impulse responses A^t B and C A^t over the horizon, then the
// local rounding errors of the increment-form step propagated through them.
#include "quell/codegen/float32_error_bound.hpp"

#include <cmath>
#include <limits>

#include "codegen/impulse_sums.hpp"
#include "quell/base/error.hpp"

namespace quell::codegen {
namespace {

constexpr double kUnitRoundoff = 0x1p-24;  // float32, round to nearest

double nonzeros(const auto& row) { return double((row.array() != 0.0).count()); }

}  // namespace

Float32ErrorBound float32_error_bound(const ControllerRealization& realization,
                                      Eigen::Index horizon) {
  const StateSpace& K = realization.controller;
  require(K.is_discrete(), "float32_error_bound: the realization must be discrete");
  require(horizon >= 1, "float32_error_bound: the horizon must be >= 1 sample, found {}", horizon);
  const Eigen::Index n = K.nx(), m = K.ny();
  const detail::ImpulseSums sums = detail::impulse_sums(K, horizon);
  const Vector x_peak = n > 0 ? Vector(sums.state_l1.rowwise().sum()) : Vector();
  const Matrix increment = K.A() - Matrix::Identity(n, n);
  Vector state_error(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double terms = nonzeros(increment.row(i)) + nonzeros(K.B().row(i));
    const double magnitude =
        increment.row(i).cwiseAbs().dot(x_peak) + K.B().row(i).cwiseAbs().sum();
    state_error[i] = (terms + 2.0) * kUnitRoundoff * magnitude + kUnitRoundoff * x_peak[i];
  }
  Float32ErrorBound b{.per_command = Vector(m),
                      .state_peak = x_peak,
                      .horizon = sums.horizon,
                      .converged = sums.converged};
  for (Eigen::Index i = 0; i < m; ++i) {
    const double terms = nonzeros(K.C().row(i)) + nonzeros(K.D().row(i));
    const double local =
        (terms + 2.0) * kUnitRoundoff * (n > 0 ? K.C().row(i).cwiseAbs().dot(x_peak) : 0.0) +
        (terms + 2.0) * kUnitRoundoff * K.D().row(i).cwiseAbs().sum();
    b.per_command[i] = (n > 0 ? sums.output_l1.row(i).dot(state_error) : 0.0) + local;
  }
  b.bound = m > 0 ? b.per_command.maxCoeff() : 0.0;
  require<NumericalError>(std::isfinite(b.bound),
                          "float32_error_bound: the bound overflowed over {} samples (an "
                          "unstable controller); shorten the horizon",
                          sums.horizon);
  return b;
}

}  // namespace quell::codegen
