// Zero-phase forward-backward filtering as MATLAB's filtfilt: odd reflection of 3(n − 1) samples
// at each end and the steady-state initial conditions of F. Gustafsson, "Determining the initial
// states in forward-backward filtering", IEEE Trans. Signal Process. 44(4), 988–992, 1996.
#include "filter_coefficients.hpp"
#include "quell/base/error.hpp"
#include "quell/signal/filter.hpp"

namespace quell {
namespace {

using Eigen::Index;

// [2x(0) − x(L..1); x; 2x(N−1) − x(N−2..N−1−L)].
Eigen::VectorXd reflected(const Eigen::Ref<const Eigen::VectorXd>& x, Index L) {
  const Index N = x.size();
  Eigen::VectorXd v(N + 2 * L);
  v.head(L) = 2.0 * x(0) - x.segment(1, L).reverse().array();
  v.segment(L, N) = x;
  v.tail(L) = 2.0 * x(N - 1) - x.segment(N - 1 - L, L).reverse().array();
  return v;
}

}  // namespace

Eigen::MatrixXd filtfilt(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                         const Eigen::Ref<const Eigen::MatrixXd>& x) {
  const detail::NormalizedFilter f = detail::normalized_filter(b, a);
  const Index L = 3 * (f.b.size() - 1);
  require(x.rows() > L,
          "filtfilt: the signal has {} samples, expected more than 3(max(len a, len b) − 1) = {}",
          x.rows(), L);
  require(x.allFinite(), "filtfilt: the signal holds a non-finite sample");
  const Eigen::VectorXd zi = detail::steady_state(f);
  Eigen::MatrixXd y(x.rows(), x.cols());
  for (Index j = 0; j < x.cols(); ++j) {
    Eigen::VectorXd v = reflected(x.col(j), L);
    Eigen::VectorXd z = zi * v(0);
    detail::filter_in_place(f, v, z);
    v.reverseInPlace();
    z = zi * v(0);
    detail::filter_in_place(f, v, z);
    v.reverseInPlace();
    y.col(j) = v.segment(L, x.rows());
  }
  return y;
}

}  // namespace quell
