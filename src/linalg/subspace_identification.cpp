// Subspace identification by SLICOT IB01AD (the processed R factor of the block Hankel matrices,
// Cholesky algorithm on their correlation matrix, the order's singular values) and IB01BD (A, C,
// B, D from R), with the workspace sizes their documentation states (SLICOT 5.0).
#include "quell/linalg/subspace_identification.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "fortran.hpp"
#include "fortran_static_state.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using fortran::fint;
using Index = Eigen::Index;

void require_data(std::span<const Matrix> u, std::span<const Matrix> y, Index s) {
  require(!y.empty() && u.size() == y.size(),
          "subspace identification: expected as many input as output records (at least one), got "
          "{} and {}",
          u.size(), y.size());
  require(s >= 2, "subspace identification: block rows must be >= 2, got {}", s);
  const Index m = u[0].cols(), l = y[0].cols();
  require(l >= 1, "subspace identification: y needs at least one output column");
  Index total = 0;
  for (std::size_t e = 0; e < y.size(); ++e) {
    const std::string experiment = y.size() > 1 ? fmt::format(" of experiment {}", e + 1) : "";
    require(u[e].cols() == m && y[e].cols() == l,
            "subspace identification: experiment {} has {} inputs and {} outputs, expected {} and "
            "{} as experiment 1",
            e + 1, u[e].cols(), y[e].cols(), m, l);
    require(u[e].rows() == y[e].rows() || m == 0,
            "subspace identification: u{} has {} samples and y {}, expected the same", experiment,
            u[e].rows(), y[e].rows());
    require(u[e].allFinite() && y[e].allFinite(),
            "subspace identification: the samples u and y{} must be finite", experiment);
    require(y.size() == 1 || y[e].rows() >= 2 * s,
            "subspace identification: experiment {} has {} samples, expected at least 2s = {} for "
            "{} block rows",
            e + 1, y[e].rows(), 2 * s, s);
    total += y[e].rows();
  }
  const Index needed = 2 * (m + l + 1) * s - 1;
  require(total >= needed,
          "subspace identification: {} samples are too few for {} block rows, expected at least "
          "2(m + l + 1)s - 1 = {}",
          total, s, needed);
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

// IB01AD over the experiments with algorithm `alg` into `factor`; returns IB01AD's INFO (1: the
// Cholesky factorization failed on sequential data).
fint compress(std::span<const Matrix> u, std::span<const Matrix> y, char alg,
              SubspaceFactor& factor) {
  const fint s = fint(factor.block_rows), m = fint(factor.inputs), l = fint(factor.outputs);
  const char meth = factor.method == SubspaceMethod::n4sid ? 'N' : 'M';
  const char jobd = factor.method == SubspaceMethod::moesp ? 'M' : 'N';
  const fint ldr = std::max(2 * (m + l) * s, 3 * m * s), nr = 2 * (m + l) * s;
  factor.R = Matrix::Zero(ldr, nr);
  factor.singular_values.resize(l * s);
  Index longest = 0;
  for (const Matrix& record : y) longest = std::max(longest, record.rows());
  // Enough for IB01AD's fast paths; for sequential QR the documentation's near-optimal
  // (NS + 2)·2(m + l)s, NS the columns of a block, capped at 4096 columns a pass.
  const fint ld_ad = std::max(4 * (m + l) * s * (m + l + 1) + (m + l) * 2 * s + 5 * (m + l) * s + 1,
                              (std::min(fint(longest) - 2 * s + 1, fint(4096)) + 2) * nr);
  std::vector<double> dwork(std::size_t(std::max(ld_ad, fint(1))));
  std::vector<fint> iwork(std::size_t(std::max({3, (m + l) * s, m * s + ldr})));
  const double rcond = 0.0, tol_order = -1.0;  // the largest logarithmic gap
  const double no_input = 0.0;  // U is not referenced for m = 0, but must be an array
  fint n = 0, iwarn = 0, info = 0;
  // IB01AD (and IB01MD, IB01MY) carry the sample count and workspace of the batches in SAVE'd
  // variables from one call to the next: the lock covers the whole sequence of batches.
  const auto lock = fortran::lock_static_state();
  for (std::size_t e = 0; e < y.size(); ++e) {
    const char batch = y.size() == 1 ? 'O' : e == 0 ? 'F' : e + 1 == y.size() ? 'L' : 'I';
    const fint nsmp = fint(y[e].rows()), ldu = std::max(nsmp, 1), ldy = nsmp;
    const double* U = m > 0 ? u[e].data() : &no_input;
    fortran::clear_argument_error();
    ib01ad_(&meth, &alg, &jobd, &batch, "N", "N", &s, &m, &l, &nsmp, U, &ldu, y[e].data(), &ldy, &n,
            factor.R.data(), &ldr, factor.singular_values.data(), &rcond, &tol_order, iwork.data(),
            dwork.data(), &ld_ad, &iwarn, &info, 1, 1, 1, 1, 1, 1);
    info = fortran::check_argument_error("IB01AD", info);
    if (info == 1) return info;
    require<NumericalError>(info == 0, "subspace identification: IB01AD: the SVD did not converge");
  }
  require<NumericalError>(iwarn != 3 && factor.singular_values(0) > 0.0,
                          "subspace identification: every singular value is zero (y is zero?)");
  factor.estimated_order = std::min(Index(n), factor.block_rows - 1);
  return info;
}

}  // namespace

SubspaceFactor subspace_factor(std::span<const Matrix> u, std::span<const Matrix> y,
                               Index block_rows, SubspaceMethod method) {
  require_data(u, y, block_rows);
  SubspaceFactor factor{
      .block_rows = block_rows, .inputs = u[0].cols(), .outputs = y[0].cols(), .method = method};
  for (const Matrix& record : y) factor.samples += record.rows();
  if (compress(u, y, 'C', factor) == 1) compress(u, y, 'Q', factor);
  return factor;
}

SubspaceModel subspace_model(const SubspaceFactor& factor, Index order) {
  require(order >= 0 && order < factor.block_rows,
          "subspace identification: order must be in 0..{} (below the block rows), got {}",
          factor.block_rows - 1, order);
  SubspaceModel model{.singular_values = factor.singular_values,
                      .order = order > 0 ? order : factor.estimated_order};
  require<NumericalError>(model.order >= 1, "subspace identification: the estimated order is 0");
  const fint s = fint(factor.block_rows), m = fint(factor.inputs), l = fint(factor.outputs);
  const fint nsmp = fint(factor.samples), ldr = fint(factor.R.rows());
  const char meth = factor.method == SubspaceMethod::n4sid ? 'N' : 'M';
  Matrix R = factor.R;  // IB01BD overwrites it
  const fint nn = fint(model.order), ldb = std::max(nn, 1), ldd = std::max(l, 1), one = 1;
  model.A.resize(nn, nn);
  model.C.resize(l, nn);
  Matrix B(ldb, std::max(m, 1)), D(ldd, std::max(m, 1));
  const fint ld_bd = bd_workspace(nn, m, l, s);
  std::vector<double> dwork(std::size_t(ld_bd), 0.0);
  std::vector<fint> iwork(std::size_t(std::max({m * s + nn, m * (nn + l), l * s, nn, 1})), 0);
  double unused = 0.0, tol_rank = 0.0;
  std::vector<fortran::flogical> bwork(1, 0);
  fint iwarn = 0, info = 0;
  const auto lock = fortran::lock_static_state();  // IB01BD reaches DLACON and MB02PD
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
