// Eigensystem realization algorithm (Juang & Pappa, J. Guidance 8(5), 1985, eqs. 16–27): the block
// Hankel matrices of the Markov parameters, their SVD (quell::svd: LAPACK DGESDD), and
// the balanced realization of the leading singular subspace, at one order or at each of a range
// from the one SVD.
#include "quell/identification/era.hpp"

#include <cmath>

#include "quell/base/error.hpp"
#include "quell/linalg/svd.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

void require_parameters(const std::vector<Matrix>& markov, double Ts) {
  require(markov.size() >= 3, "era: expected at least 3 Markov parameters (h0, h1, h2), got {}",
          markov.size());
  require(std::isfinite(Ts) && Ts > 0.0, "era: the sample time Ts must be positive, got {}", Ts);
  for (std::size_t k = 0; k < markov.size(); ++k) {
    require(markov[k].rows() == markov[0].rows() && markov[k].cols() == markov[0].cols(),
            "era: Markov parameter h{} is {}x{}, expected {}x{} as h0", k, markov[k].rows(),
            markov[k].cols(), markov[0].rows(), markov[0].cols());
    require(markov[k].allFinite(), "era: Markov parameter h{} is not finite", k);
  }
  require(markov[0].size() > 0, "era: the Markov parameters are empty (no input or no output)");
}

// [h_{i+j+shift}] for block rows i < r and block columns j < s.
Matrix block_hankel(const std::vector<Matrix>& markov, Index r, Index s, Index shift) {
  const Index p = markov[0].rows(), m = markov[0].cols();
  Matrix H(r * p, s * m);
  for (Index i = 0; i < r; ++i)
    for (Index j = 0; j < s; ++j) H.block(i * p, j * m, p, m) = markov[std::size_t(i + j + shift)];
  return H;
}

Index chosen_order(const Vector& sigma, const EraOptions& options) {
  const Index above_zero = (sigma.array() > 0.0).count();
  if (options.order > 0) {
    require(options.order <= above_zero,
            "era: order {} requested, but the Hankel matrix has {} nonzero singular values",
            options.order, above_zero);
    return options.order;
  }
  require(options.order == 0, "era: order must be >= 0 (0: automatic), got {}", options.order);
  require(options.rtol > 0.0 && options.rtol < 1.0, "era: rtol must be in (0, 1), got {}",
          options.rtol);
  return (sigma.array() > options.rtol * sigma(0)).count();
}

// The block Hankel matrix H₀ of r block rows, its SVD and the shifted H₁: every order's
// realization follows from them.
struct HankelSvd {
  Index rows = 0;
  Matrix H1;
  SingularValueDecomposition d;
};

HankelSvd hankel_svd(const std::vector<Matrix>& markov, double Ts, Index rows) {
  require_parameters(markov, Ts);
  const Index N = Index(markov.size());
  const Index r = rows > 0 ? rows : (N - 1) / 2;
  require(r >= 1 && r <= N - 2, "era: rows must be in 1..{} for {} Markov parameters, got {}",
          N - 2, N, r);
  const Index s = N - 1 - r;  // H₁ reaches h_{r+s} = h_{N−1}
  return {r, block_hankel(markov, r, s, 2), svd(block_hankel(markov, r, s, 1))};
}

// The balanced realization of the n leading singular values.
EraResult realize(const HankelSvd& h, const Matrix& D, Index n, double Ts) {
  const Index p = D.rows(), m = D.cols();
  const Vector root = h.d.sigma.head(n).cwiseSqrt();
  const Matrix Un = h.d.U.leftCols(n), Vn = h.d.V.leftCols(n);
  const Matrix A = root.cwiseInverse().asDiagonal() * (Un.transpose() * h.H1 * Vn) *
                   root.cwiseInverse().asDiagonal();
  const Matrix B = (root.asDiagonal() * Vn.transpose()).leftCols(m);
  const Matrix C = (Un * root.asDiagonal()).topRows(p);
  return {StateSpace(A, B, C, D, Ts), h.d.sigma, n, h.rows};
}

}  // namespace

EraResult era(const std::vector<Matrix>& markov, double Ts, const EraOptions& options) {
  const HankelSvd h = hankel_svd(markov, Ts, options.rows);
  const Index n = chosen_order(h.d.sigma, options);
  require(n >= 1, "era: no singular value above rtol·σ1 (the parameters after h0 are zero)");
  return realize(h, markov[0], n, Ts);
}

std::vector<EraResult> era_orders(const std::vector<Matrix>& markov, double Ts, Index min_order,
                                  Index max_order, Index rows) {
  require(min_order >= 1 && min_order <= max_order,
          "era: expected orders 1 <= min <= max, got {}..{}", min_order, max_order);
  const HankelSvd h = hankel_svd(markov, Ts, rows);
  chosen_order(h.d.sigma, {.order = max_order});
  std::vector<EraResult> realized;
  for (Index n = min_order; n <= max_order; ++n) realized.push_back(realize(h, markov[0], n, Ts));
  return realized;
}

std::vector<Matrix> markov_parameters(const Matrix& response, Eigen::Index inputs,
                                      bool free_decay) {
  require(inputs >= 1 && response.cols() % inputs == 0,
          "{} response columns do not split into {} equal groups (one per input)", response.cols(),
          inputs);
  const Eigen::Index outputs = response.cols() / inputs;
  std::vector<Matrix> markov;
  if (free_decay) markov.push_back(Matrix::Zero(outputs, inputs));
  for (Eigen::Index k = 0; k < response.rows(); ++k)
    markov.push_back(response.row(k).reshaped(outputs, inputs));
  return markov;
}

}  // namespace quell
