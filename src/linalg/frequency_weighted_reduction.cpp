// Frequency-weighted model reduction through SLICOT AB09ID: Enns's weighted Gramians (Enns,
// "Model reduction with balanced realizations: an error bound and a frequency weighted
// generalization", Proc. 23rd CDC, 1984) with the square-root B&T or SPA formulas (Varga &
// Anderson), the unstable part split off first (TB01KD) and kept; the workspace bound from the
// routine's documentation and its INFO in words.
#include "quell/linalg/frequency_weighted_reduction.hpp"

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

std::string ab09id_reason(fint info) {
  switch (info) {
    case 1:
      return "the ordered real Schur form of A failed (AB09ID INFO = 1)";
    case 2:
      return "the stable and unstable parts could not be separated: eigenvalues too close "
             "(AB09ID INFO = 2)";
    case 3:
    case 4:
      return fmt::format(
          "the output weight V could not be brought to Schur form or factorized (AB09ID INFO = "
          "{})",
          info);
    case 5:
      return "the output weight V has an observable pole on the stability boundary (AB09ID INFO "
             "= 5)";
    case 6:
    case 7:
      return fmt::format(
          "the input weight W could not be brought to Schur form or factorized (AB09ID INFO = {})",
          info);
    case 8:
      return "the input weight W has a controllable pole on the stability boundary (AB09ID INFO "
             "= 8)";
    case 9:
      return "an eigenvalue computation failed (AB09ID INFO = 9)";
    case 10:
      return "the Hankel singular values could not be computed (AB09ID INFO = 10)";
    default:
      return fmt::format("AB09ID INFO = {}", info);
  }
}

struct Sizes {
  fint n, m, p, nv, pv, nw, mw;
  bool left, right;
};

// AB09ID's LDWORK lower bound (its documentation, term by term).
fint ab09id_workspace(const Sizes& s) {
  const fint nn = s.n * s.n, nnv = s.n + s.nv, nnw = s.n + s.nw, ppv = std::max(s.p, s.pv);
  const fint lleft = s.left && s.pv > 0 ? nnv * (nnv + std::max(nnv, s.pv) + 5) : s.n * (s.p + 5);
  const fint lright = s.right && s.mw > 0 ? nnw * (nnw + std::max(nnw, s.mw) + 5) : s.n * (s.m + 5);
  fint lw = 2 * nn + std::max({fint{1}, lleft, lright, 2 * nn + 5 * s.n, s.n * std::max(s.m, s.p)});
  if (s.left && s.nv > 0) {
    const fint lcf = s.pv * (s.nv + s.pv) + s.pv * s.nv +
                     std::max({s.nv * (s.nv + 5), s.pv * (s.pv + 2), 4 * ppv});
    lw = s.pv == s.p
             ? std::max({lw, lcf, s.nv + std::max(s.nv, 3 * s.p)})
             : std::max(lw, ppv * (2 * s.nv + ppv) + std::max(lcf, s.nv + std::max(s.nv, 3 * ppv)));
  }
  if (s.right && s.nw > 0) {
    lw = s.mw == s.m ? std::max(lw, s.nw + std::max(s.nw, 3 * s.m))
                     : std::max(lw, 2 * s.nw * std::max(s.m, s.mw) + s.nw +
                                        std::max({s.nw, 3 * s.m, 3 * s.mw}));
    lw = std::max(lw, s.mw * (s.nw + s.mw) +
                          std::max({s.nw * (s.nw + 5), s.mw * (s.mw + 2), 4 * s.mw, 4 * s.m}));
  }
  return lw;
}

// M in a column-major array of at least max(1, rows) × max(1, cols), zero-padded.
Matrix padded(const Matrix& M, fint rows, fint cols) {
  Matrix P = Matrix::Zero(std::max<fint>(1, rows), std::max<fint>(1, cols));
  P.topLeftCorner(M.rows(), M.cols()) = M;
  return P;
}

void require_model(const char* name, const StateMatrices& s) {
  require(s.A.rows() == s.A.cols() && s.B.rows() == s.A.rows() && s.C.cols() == s.A.rows() &&
              s.D.rows() == s.C.rows() && s.D.cols() == s.B.cols(),
          "frequency_weighted_reduction: {}: A {}x{}, B {}x{}, C {}x{}, D {}x{} do not fit", name,
          s.A.rows(), s.A.cols(), s.B.rows(), s.B.cols(), s.C.rows(), s.C.cols(), s.D.rows(),
          s.D.cols());
  require(s.A.allFinite() && s.B.allFinite() && s.C.allFinite() && s.D.allFinite(),
          "frequency_weighted_reduction: {} has non-finite entries", name);
}

}  // namespace

WeightedReductionResult frequency_weighted_reduction(const StateMatrices& G,
                                                     const std::optional<StateMatrices>& V,
                                                     const std::optional<StateMatrices>& W,
                                                     Eigen::Index order, bool discrete,
                                                     bool singular_perturbation) {
  require_model("G", G);
  const Sizes s{static_cast<fint>(G.A.rows()),
                static_cast<fint>(G.B.cols()),
                static_cast<fint>(G.C.rows()),
                V ? static_cast<fint>(V->A.rows()) : 0,
                V ? static_cast<fint>(V->C.rows()) : 0,
                W ? static_cast<fint>(W->A.rows()) : 0,
                W ? static_cast<fint>(W->B.cols()) : 0,
                V.has_value(),
                W.has_value()};
  if (V) {
    require_model("the output weight V", *V);
    require(V->B.cols() == s.p,
            "frequency_weighted_reduction: the output weight V must have {} "
            "inputs (the outputs of G), got {}",
            s.p, V->B.cols());
  }
  if (W) {
    require_model("the input weight W", *W);
    require(W->C.rows() == s.m,
            "frequency_weighted_reduction: the input weight W must have {} "
            "outputs (the inputs of G), got {}",
            s.m, W->C.rows());
  }
  require(order >= 0 && order <= s.n, "frequency_weighted_reduction: order {} is outside 0..{}",
          order, s.n);
  const char dico = discrete ? 'D' : 'C', jobc = 'S', jobo = 'S', equil = 'N', ordsel = 'F';
  const char job = singular_perturbation ? 'S' : 'B';
  const char weight = s.left ? (s.right ? 'B' : 'L') : (s.right ? 'R' : 'N');
  const fint ldn = std::max<fint>(1, s.n), ldp = std::max<fint>(1, s.p);
  Matrix A = padded(G.A, s.n, s.n), B = padded(G.B, s.n, s.m), C = padded(G.C, s.p, s.n),
         D = padded(G.D, s.p, s.m);
  const StateMatrices none{Matrix(0, 0), Matrix(0, 0), Matrix(0, 0), Matrix(0, 0)};
  const StateMatrices& v = V ? *V : none;
  const StateMatrices& w = W ? *W : none;
  Matrix Av = padded(v.A, s.nv, s.nv), Bv = padded(v.B, s.nv, s.p), Cv = padded(v.C, s.pv, s.nv),
         Dv = padded(v.D, s.pv, s.p);
  Matrix Aw = padded(w.A, s.nw, s.nw), Bw = padded(w.B, s.nw, s.mw), Cw = padded(w.C, s.m, s.nw),
         Dw = padded(w.D, s.m, s.mw);
  const fint ldav = std::max<fint>(1, s.nv), ldcv = std::max<fint>(1, s.pv);
  const fint ldaw = std::max<fint>(1, s.nw), ldcw = std::max<fint>(1, s.m);
  fint nr = static_cast<fint>(order), ns = 0, iwarn = 0, info = 0;
  const double alpha = discrete ? 1.0 : 0.0, alphac = 0.0, alphao = 0.0, tol1 = 0.0, tol2 = 0.0;
  Vector hsv(std::max<fint>(1, s.n));
  const fint ldwork = 2 * ab09id_workspace(s) + 64 * (s.n + s.nv + s.nw + 1);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<fint> iwork(static_cast<std::size_t>(
      std::max({fint{3}, 2 * s.n, s.nv + std::max(s.p, s.pv), s.nw + std::max(s.m, s.mw)})));
  const auto lock = fortran::lock_static_state();  // AB09ID reaches MB01PD
  fortran::clear_argument_error();
  ab09id_(&dico, &jobc, &jobo, &job, &weight, &equil, &ordsel, &s.n, &s.m, &s.p, &s.nv, &s.pv,
          &s.nw, &s.mw, &nr, &alpha, &alphac, &alphao, A.data(), &ldn, B.data(), &ldn, C.data(),
          &ldp, D.data(), &ldp, Av.data(), &ldav, Bv.data(), &ldav, Cv.data(), &ldcv, Dv.data(),
          &ldcv, Aw.data(), &ldaw, Bw.data(), &ldaw, Cw.data(), &ldcw, Dw.data(), &ldcw, &ns,
          hsv.data(), &tol1, &tol2, iwork.data(), dwork.data(), &ldwork, &iwarn, &info, 1, 1, 1, 1,
          1, 1, 1);
  fortran::check_argument_error("AB09ID", info);
  require<NumericalError>(info == 0, "frequency_weighted_reduction: {}", ab09id_reason(info));
  WeightedReductionResult r{{A.topLeftCorner(nr, nr), B.topLeftCorner(nr, s.m),
                             C.topLeftCorner(s.p, nr), D.topLeftCorner(s.p, s.m)},
                            hsv.head(ns),
                            ns,
                            static_cast<int>(iwarn)};
  return r;
}

}  // namespace quell
