// The suboptimal central H∞ controller through SLICOT SB10FD (Glover & Doyle, Syst. Control Lett.
// 11, 1988, as modified by Petkov, Gu & Konstantinov, 1998), with its workspace bound and its INFO
// in words.
#include "quell/linalg/hinf_central_controller.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using fortran::fint;

std::string sb10fd_reason(fint info) {
  switch (info) {
    case 1:
      return "[A - jwI, B2; C1, D12] is not of full column rank (SB10FD INFO = 1)";
    case 2:
      return "[A - jwI, B1; C2, D21] is not of full row rank (SB10FD INFO = 2)";
    case 3:
      return "D12 is not of full column rank (SB10FD INFO = 3)";
    case 4:
      return "D21 is not of full row rank (SB10FD INFO = 4)";
    case 5:
      return "an SVD did not converge (SB10FD INFO = 5)";
    case 6:
      return "the controller is not admissible, rho(X Y) >= gamma^2 (SB10FD INFO = 6)";
    case 7:
      return "the X-Riccati equation has no stabilizing solution >= 0 (SB10FD INFO = 7)";
    case 8:
      return "the Y-Riccati equation has no stabilizing solution >= 0 (SB10FD INFO = 8)";
    case 9:
      return "I + Tu D11hat Ty D22 is singular (SB10FD INFO = 9)";
    default:
      return fmt::format("SB10FD INFO = {}", info);
  }
}

// SB10FD's workspace upper bound from its documentation (Q = max(M1, M2, NP1, NP2)).
fint sb10fd_workspace(fint n, fint q) {
  const fint a = 2 * q * (3 * q + 2 * n);
  const fint b =
      std::max({fint{1}, (n + q) * (n + q + 6), q * (q + std::max({n, q, fint{5}}) + 1)});
  const fint c =
      2 * n * (n + 2 * q) +
      std::max(
          {fint{1},
           4 * q * q + std::max(2 * q, 3 * n * n + std::max(2 * n * q, 10 * n * n + 12 * n + 5)),
           q * (3 * n + 3 * q + std::max(2 * n, 4 * q + std::max(n, q)))});
  return a + std::max(b, c);
}

}  // namespace

HinfCentralResult hinf_central_controller(const Matrix& A, const Matrix& B, const Matrix& C,
                                          const Matrix& D, Eigen::Index nmeas, Eigen::Index ncon,
                                          double gamma) {
  require(A.rows() == A.cols() && B.rows() == A.rows() && C.cols() == A.rows() &&
              D.rows() == C.rows() && D.cols() == B.cols(),
          "hinf_central_controller: A {}x{}, B {}x{}, C {}x{}, D {}x{} do not fit", A.rows(),
          A.cols(), B.rows(), B.cols(), C.rows(), C.cols(), D.rows(), D.cols());
  require(ncon >= 1 && ncon < B.cols() && nmeas >= 1 && nmeas < C.rows(),
          "hinf_central_controller: ncon = {} and nmeas = {} do not fit {} inputs and {} outputs",
          ncon, nmeas, B.cols(), C.rows());
  const auto n = static_cast<fint>(A.rows()), m = static_cast<fint>(B.cols()),
             np = static_cast<fint>(C.rows()), nc = static_cast<fint>(ncon),
             nm = static_cast<fint>(nmeas);
  const fint q = std::max({m - nc, nc, np - nm, nm});
  const fint ldwork = sb10fd_workspace(n, q);
  HinfControllerMatrices K{Matrix(n, n), Matrix(n, nm), Matrix(nc, n), Matrix(nc, nm)};
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<fint> iwork(static_cast<std::size_t>(std::max(2 * std::max({n, q}), n * n)));
  std::vector<fortran::flogical> bwork(static_cast<std::size_t>(2 * n));
  double rcond[4];
  const double tol = 0.0;  // SB10FD's default sqrt(eps) for the D12/D21 normalization
  fint info = 0;
  fortran::clear_argument_error();
  sb10fd_(&n, &m, &np, &nc, &nm, &gamma, A.data(), &n, B.data(), &n, C.data(), &np, D.data(), &np,
          K.Ak.data(), &n, K.Bk.data(), &n, K.Ck.data(), &nc, K.Dk.data(), &nc, rcond, &tol,
          iwork.data(), dwork.data(), &ldwork, bwork.data(), &info);
  fortran::check_argument_error("SB10FD", info);
  if (info != 0) return {std::nullopt, int(info), sb10fd_reason(info)};
  if (!(K.Ak.allFinite() && K.Bk.allFinite() && K.Ck.allFinite() && K.Dk.allFinite()))
    return {std::nullopt, 0, "SB10FD returned a non-finite controller"};
  return {std::move(K), 0, ""};
}

}  // namespace quell
