// Eigensystem realization algorithm (Juang & Pappa, "An eigensystem realization algorithm for
// modal parameter identification and model reduction", J. Guidance 8(5), 1985): a discrete
// state-space model from the Markov parameters (impulse response) of a system, by the SVD of
// their block Hankel matrix — the modal tester's route from a hammer or free-decay record to
// frequencies, damping and mode shapes at the sensors.
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

struct EraOptions {
  Eigen::Index order = 0;  // states of the model; 0: every singular value above rtol·σ₁
  double rtol = 1e-8;      // the automatic order's threshold, relative to σ₁
  Eigen::Index rows = 0;   // block rows of the Hankel matrix; 0: half the parameters after h₀
};

struct EraResult {
  StateSpace model;        // discrete, sample time Ts: x[k+1] = A x + B u, y = C x + D u
  Vector singular_values;  // of the block Hankel matrix, descending (choose the order)
  Eigen::Index order = 0;  // states kept
  Eigen::Index rows = 0;   // block rows of the Hankel matrix
};

// markov[k] = h_k (p×m): h₀ = D, h_k = C A^{k−1} B for k ≥ 1 (the response at sample k to a unit
// pulse in each input, one column per input). With r block rows and s = N − 1 − r block columns
// (N parameters), H₀ = [h_{i+j+1}] (rp × sm) = U Σ Vᵀ, and with the n leading singular values:
// A = Σₙ^{−½} Uₙᵀ H₁ Vₙ Σₙ^{−½} (H₁ the Hankel matrix shifted by one sample), B the first m
// columns of Σₙ^{½} Vₙᵀ, C the first p rows of Uₙ Σₙ^{½}, D = h₀ — a balanced realization. Exact
// (to rounding) for noise-free parameters of a system of order ≤ n when r·p and s·m are ≥ n.
// Throws InvalidArgument for fewer than 3 parameters, parameters of unequal sizes or not finite,
// Ts ≤ 0, rows outside 1..N−2, or an order larger than min(rp, sm) or than the singular values
// above zero.
EraResult era(const std::vector<Matrix>& markov, double Ts, const EraOptions& options = {});

// The realizations of orders min_order..max_order (1 ≤ min_order ≤ max_order) from one SVD of H₀
// with `rows` block rows (0: as era's default): each as era at that order, what a stabilization
// diagram needs. Throws as era (for max_order), and InvalidArgument for orders outside these
// bounds.
std::vector<EraResult> era_orders(const std::vector<Matrix>& markov, double Ts,
                                  Eigen::Index min_order, Eigen::Index max_order,
                                  Eigen::Index rows = 0);

// The Markov parameters of a sampled response: row k of `response` (samples × p·m) is h_k, its
// columns the p outputs for input 1, then for input 2, and so on. A free decay y_k = C A^k x0
// (one group of p columns per initial state) is h_{k+1} = C A^k B with B = x0: its rows follow
// h_0 = 0 (`free_decay`). Throws InvalidArgument when the columns do not split into `inputs`
// (≥ 1) equal groups ("N response columns do not split into M equal groups (one per input)").
std::vector<Matrix> markov_parameters(const Matrix& response, Eigen::Index inputs, bool free_decay);

}  // namespace quell
