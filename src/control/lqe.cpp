// Kalman filter gain by duality with the regulator (Kalman & Bucy, "New results in linear
// filtering and prediction theory", J. Basic Eng. 83, 1961; Anderson & Moore, Optimal Filtering,
// 1979, §3.4 and §10.1): the estimator Riccati equation of (A, C, G Qn Gᵀ, Rn, G Nn) is the
// regulator equation of (Aᵀ, Cᵀ, G Qn Gᵀ, Rn, G Nn), and L = Kᵀ.
#include "quell/control/lqe.hpp"

#include "quell/base/error.hpp"
#include "regulator.hpp"

namespace quell {
namespace {

constexpr control_detail::ProblemWords kEstimatorWords{
    .routine = "lqe",
    .Q = "G Qn G^T",
    .R = "Rn",
    .N = "G Nn",
    .pair = "(A, C)",
    .stabilizable = "detectable",
    .signals = "the outputs",
    .unobserved = "not excited by the process noise G w",
};

}  // namespace

LqeResult lqe(const StateSpace& sys, const Matrix& G, const Matrix& Qn, const Matrix& Rn,
              const Matrix& Nn) {
  const Eigen::Index n = sys.nx(), p = sys.ny();
  require(G.rows() == n, "lqe: G must have {} rows (states), got {}x{}", n, G.rows(), G.cols());
  const Eigen::Index g = G.cols();
  const control_detail::ProblemWords noise_words{.routine = "lqe", .Q = "Qn", .R = "Rn", .N = "Nn"};
  control_detail::require_weight_shapes(noise_words, g, p, Qn, Rn, Nn);
  require(G.allFinite(), "lqe: G has non-finite entries (NaN or Inf)");
  control_detail::require_positive_definite("lqe", "Rn", 0.5 * (Rn + Rn.transpose()));
  control_detail::require_semidefinite_cost(noise_words, Qn, Rn, Nn);
  const Matrix At = sys.A().transpose(), Ct = sys.C().transpose();
  const Matrix W = G * Qn * G.transpose();
  const Matrix cross = Nn.size() == 0 ? Matrix() : Matrix(G * Nn);
  LqrResult dual = control_detail::solve_regulator(
      kEstimatorWords, {At, Ct, 0.5 * (W + W.transpose()), Rn, cross, sys.state_names(), sys.Ts()});
  return {dual.K.transpose(), std::move(dual.X), std::move(dual.poles), dual.residual};
}

}  // namespace quell
