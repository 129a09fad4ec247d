// Symmetric matrix–vector and matrix–matrix products of the reference BLAS interface (DSYMV,
// DSYMM; Dongarra et al., ACM TOMS 14 and 16, 1988/1990), lower triangle.
#include "quell/linalg/symmetric_product.hpp"

#include "fortran.hpp"
#include "quell/base/error.hpp"

namespace quell {

using fortran::fint;

void symmetric_times(const Matrix& S, Eigen::Ref<const Vector> x, Eigen::Ref<Vector> y) {
  require(S.rows() == S.cols() && x.size() == S.rows() && y.size() == S.rows(),
          "symmetric_times: S is {}x{}, x has {} and y {} entries; expected a square S and "
          "vectors of its order",
          S.rows(), S.cols(), x.size(), y.size());
  require(x.data() + x.size() <= y.data() || y.data() + y.size() <= x.data(),
          "symmetric_times: x and y overlap");
  const fint n = static_cast<fint>(S.rows()), one = 1;
  if (n == 0) return;
  const double alpha = 1.0, beta = 0.0;
  fortran::clear_argument_error();
  dsymv_("L", &n, &alpha, S.data(), &n, x.data(), &one, &beta, y.data(), &one, 1);
  fortran::check_argument_error("DSYMV", 0);
}

Matrix symmetric_times(const Matrix& S, const Matrix& X) {
  require(S.rows() == S.cols() && X.rows() == S.rows(),
          "symmetric_times: S is {}x{} and X {}x{}; expected a square S with as many rows as X",
          S.rows(), S.cols(), X.rows(), X.cols());
  Matrix product(X.rows(), X.cols());
  const fint m = static_cast<fint>(X.rows()), n = static_cast<fint>(X.cols());
  if (m == 0 || n == 0) return product;
  const double alpha = 1.0, beta = 0.0;
  fortran::clear_argument_error();
  dsymm_("L", "L", &m, &n, &alpha, S.data(), &m, X.data(), &m, &beta, product.data(), &m, 1, 1);
  fortran::check_argument_error("DSYMM", 0);
  return product;
}

}  // namespace quell
