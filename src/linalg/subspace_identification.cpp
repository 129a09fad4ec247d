// Subspace identification by SLICOT IB01AD (the processed R factor of the block Hankel matrices,
// Cholesky algorithm on their correlation matrix, the order's singular values) and IB01BD (A, C,
// B, D from R), with the workspace sizes their documentation states (SLICOT 5.0).
#include "quell/linalg/subspace_identification.hpp"

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using fortran::fint;
using Index = Eigen::Index;

void require_data(const Matrix& u, const Matrix& y, Index s, Index order) {
  require(y.cols() >= 1, "subspace identification: y needs at least one output column");
  require(u.rows() == y.rows() || u.cols() == 0,
          "subspace identification: u has {} samples and y {}, expected the same", u.rows(),
          y.rows());
  require(u.allFinite() && y.allFinite(),
          "subspace identification: the samples u and y must be finite");
  require(s >= 2, "subspace identification: block rows must be >= 2, got {}", s);
  const Index needed = 2 * (u.cols() + y.cols() + 1) * s - 1;
  require(y.rows() >= needed,
          "subspace identification: {} samples are too few for {} block rows, expected at least "
          "2(m + l + 1)s - 1 = {}",
          y.rows(), s, needed);
  require(order >= 0 && order < s,
          "subspace identification: order must be in 0..{} (below the block rows), got {}", s - 1,
          order);
}

// IB01BD's LDWORK for JOB 'A', JOBCK 'N' (its documentation, METH 'N' and 'M'), doubled for
// the blocked routines.
fint bd_workspace(Index n, Index m, Index l, Index s) {
  const Index ls = l * s, lsl = (l * s - l) * n;
  const Index n4sid = ls * n +
                      std::max({lsl + 2 * n + (2 * m + l) * s + l, 2 * lsl + n * n + 8 * n,
                                n + 4 * (m * s + n) + 1, m * s + 3 * n + l}) +
                      ls * n + m * s * (n + l) * (m * (n + l) + 1) +
                      std::max((n + l) * (n + l), 4 * m * (n + l) + 1);
  const Index moesp = std::max({2 * lsl + n * n + 7 * n, lsl + n + 6 * m * s,
                                lsl + n + std::max(l + m * s, ls + std::max(3 * ls + 1, m))});
  return fint(2 * std::max(n4sid, moesp));
}

}  // namespace

SubspaceModel subspace_identification(const Matrix& u, const Matrix& y, Index block_rows,
                                      Index order, SubspaceMethod method) {
  require_data(u, y, block_rows, order);
  const fint s = fint(block_rows), m = fint(u.cols()), l = fint(y.cols()), nsmp = fint(y.rows());
  const char meth = method == SubspaceMethod::n4sid ? 'N' : 'M';
  const char jobd = method == SubspaceMethod::moesp ? 'M' : 'N';
  const fint ldr = std::max(2 * (m + l) * s, 3 * m * s);
  Matrix R = Matrix::Zero(ldr, 2 * (m + l) * s);
  SubspaceModel model;
  model.singular_values.resize(l * s);
  const fint ldu = std::max(nsmp, 1), ldy = nsmp;
  const double no_input = 0.0;  // U is not referenced for m = 0, but must be an array
  const double* U = m > 0 ? u.data() : &no_input;
  const fint ld_ad = 4 * (m + l) * s * (m + l + 1) + (m + l) * 2 * s + 5 * (m + l) * s + 1;
  std::vector<double> dwork(std::size_t(std::max(ld_ad, fint(1))));
  std::vector<fint> iwork(std::size_t(std::max({3, (m + l) * s, m * s + ldr})));
  const double rcond = 0.0, tol_order = order > 0 ? 0.0 : -1.0;
  fint n = 0, iwarn = 0, info = 0;
  fortran::clear_argument_error();
  ib01ad_(&meth, "C", &jobd, "O", "N", "N", &s, &m, &l, &nsmp, U, &ldu, y.data(), &ldy, &n,
          R.data(), &ldr, model.singular_values.data(), &rcond, &tol_order, iwork.data(),
          dwork.data(), &ld_ad, &iwarn, &info, 1, 1, 1, 1, 1, 1);
  info = fortran::check_argument_error("IB01AD", info);
  require<NumericalError>(info == 0, "subspace identification: IB01AD: the SVD did not converge");
  require<NumericalError>(iwarn != 3 && model.singular_values(0) > 0.0,
                          "subspace identification: every singular value is zero (y is zero?)");
  model.order = order > 0 ? order : std::min(Index(n), block_rows - 1);
  require<NumericalError>(model.order >= 1, "subspace identification: the estimated order is 0");
  const fint nn = fint(model.order), ldb = std::max(nn, 1), ldd = std::max(l, 1), one = 1;
  model.A.resize(nn, nn);
  model.C.resize(l, nn);
  Matrix B(ldb, std::max(m, 1)), D(ldd, std::max(m, 1));
  const fint ld_bd = bd_workspace(nn, m, l, s);
  dwork.assign(std::size_t(ld_bd), 0.0);
  iwork.assign(std::size_t(std::max({m * s + nn, m * (nn + l), l * s, nn, 1})), 0);
  double unused = 0.0, tol_rank = 0.0;
  std::vector<fortran::flogical> bwork(1, 0);
  fortran::clear_argument_error();
  ib01bd_(&meth, "A", "N", &s, &nn, &m, &l, &nsmp, R.data(), &ldr, model.A.data(), &nn,
          model.C.data(), &l, B.data(), &ldb, D.data(), &ldd, &unused, &one, &unused, &one, &unused,
          &one, &unused, &one, &tol_rank, iwork.data(), dwork.data(), &ld_bd, bwork.data(), &iwarn,
          &info, 1, 1, 1);
  info = fortran::check_argument_error("IB01BD", info);
  require<NumericalError>(info != 2, "subspace identification: IB01BD: the SVD did not converge");
  require<NumericalError>(info == 0,
                          "subspace identification: IB01BD: a singular triangular factor (info "
                          "{}): the input does not excite the system enough for order {}",
                          info, nn);
  model.B = B.topLeftCorner(nn, m);
  model.D = D.topLeftCorner(l, m);
  require<NumericalError>(
      model.A.allFinite() && model.B.allFinite() && model.C.allFinite() && model.D.allFinite(),
      "subspace identification: the identified matrices are not finite");
  return model;
}

}  // namespace quell
