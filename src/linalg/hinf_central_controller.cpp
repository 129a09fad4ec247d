// The suboptimal central H∞ controller through SLICOT SB10FD (continuous; Glover & Doyle, Syst.
// Control Lett. 11, 1988, as modified by Petkov, Gu & Konstantinov, 1998) and SLICOT SB10DD
// (discrete; Green & Limebeer, "Linear Robust Control", 1995; Petkov, Gu & Konstantinov,
// Leicester report 99-8, 1999), with their workspace bounds and their INFO in words.
//
// Two properties of SB10FD that the wrapper works around:
// - SB10PD (called by SB10FD) forms Q21 by DLACPY('Full', ND2, M1, DWORK(IQ+NP2), M1, DWORK(IQ),
//   M1) with ND2 = M1 - NP2: column by column it moves rows NP2+1..M1 onto rows 1..ND2 of the same
//   array. When ND2 > NP2 (more than twice as many exogenous inputs as measurements) source and
//   destination overlap, which Fortran forbids for two dummy arguments; gfortran compiles DLACPY's
//   inner loop to memcpy, so the copy is undefined behaviour (AddressSanitizer reports
//   memcpy-param-overlap). The wrapper pads the plant with k = M1 - 2 NP2 decoupled measurements
//   y_e = s w_e of new exogenous inputs (B1, D11 columns and C2 rows zero), so that ND2 <= NP2.
//   The padded problem is the original one plus a channel that carries no information on the
//   state: its Y-Riccati equation is block diagonal, the central controller's gain on y_e is zero
//   and its gain on y is the original controller's (Zhou, Doyle & Glover, Robust and Optimal
//   Control, 1996, Thm. 17.1). s = sigma_max(D21) keeps SB10PD's RCOND(2) test unchanged.
// - SB10QD calls SB02RD with JOB = 'All', which estimates condition numbers through DLACON (its
//   reverse-communication state is in SAVE variables) and solves through MB02PD (SAVE'd RPVGRW):
//   SB10FD is not reentrant, so calls hold the lock of fortran_static_state.hpp (as SB10DD's,
//   which reaches the same routines).
#include "quell/linalg/hinf_central_controller.hpp"

#include <fmt/format.h>

#include <Eigen/SVD>
#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "fortran_static_state.hpp"
#include "generalized_plant_checks.hpp"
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

std::string sb10dd_reason(fint info) {
  switch (info) {
    case 1:
      return "[A - e^(jt) I, B2; C1, D12] is not of full column rank (SB10DD INFO = 1)";
    case 2:
      return "[A - e^(jt) I, B1; C2, D21] is not of full row rank (SB10DD INFO = 2)";
    case 3:
      return "D12 is not of full column rank (SB10DD INFO = 3)";
    case 4:
      return "D21 is not of full row rank (SB10DD INFO = 4)";
    case 5:
      return "the controller is not admissible, gamma too small (SB10DD INFO = 5)";
    case 6:
      return "the X-Riccati equation was not solved (SB10DD INFO = 6)";
    case 7:
      return "the Z-Riccati equation was not solved (SB10DD INFO = 7)";
    case 8:
      return "I + DKhat D22 is singular (SB10DD INFO = 8)";
    case 9:
      return "an SVD did not converge (SB10DD INFO = 9)";
    default:
      return fmt::format("SB10DD INFO = {}", info);
  }
}

// SB10DD's workspace upper bound from its documentation (Q = max(M1, M2, NP1, NP2)).
fint sb10dd_workspace(fint n, fint m, fint q) {
  const fint mq = std::max(m, 2 * q);
  return std::max((n + q) * (n + q + 6),
                  13 * n * n + m * m + 2 * q * q + n * (m + q) +
                      std::max(m * (m + 7 * n), 2 * q * (8 * n + m + 2 * q)) + 6 * n +
                      std::max({14 * n + 23, 16 * n, 2 * n + mq, 3 * mq}));
}

// The generalized plant with inputs [w; w_e; u] and outputs [z; y; y_e], y_e = s w_e (see the
// first comment of this file); k = 0 returns the plant unchanged.
struct PaddedPlant {
  Matrix A, B, C, D;
};

PaddedPlant pad_measurements(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                             Eigen::Index nmeas, Eigen::Index ncon, Eigen::Index k) {
  if (k == 0) return {A, B, C, D};
  const Eigen::Index n = A.rows(), m1 = B.cols() - ncon, np1 = C.rows() - nmeas;
  const double sigma_max =
      Eigen::JacobiSVD<Matrix>(D.bottomLeftCorner(nmeas, m1)).singularValues()(0);
  const double s = sigma_max > 0.0 ? sigma_max : 1.0;
  PaddedPlant p{A, Matrix::Zero(n, B.cols() + k), Matrix::Zero(C.rows() + k, n),
                Matrix::Zero(D.rows() + k, D.cols() + k)};
  p.B.leftCols(m1) = B.leftCols(m1);
  p.B.rightCols(ncon) = B.rightCols(ncon);
  p.C.topRows(C.rows()) = C;
  p.D.topLeftCorner(D.rows(), m1) = D.leftCols(m1);
  p.D.topRightCorner(D.rows(), ncon) = D.rightCols(ncon);
  p.D.block(np1 + nmeas, m1, k, k) = s * Matrix::Identity(k, k);
  return p;
}

}  // namespace

HinfCentralResult hinf_central_controller(const Matrix& A, const Matrix& B, const Matrix& C,
                                          const Matrix& D, Eigen::Index nmeas, Eigen::Index ncon,
                                          double gamma) {
  linalg_detail::require_generalized_plant("hinf_central_controller", A, B, C, D, nmeas, ncon,
                                           /*square_blocks=*/false);
  const Eigen::Index pad = std::max<Eigen::Index>(0, B.cols() - ncon - 2 * nmeas);
  const PaddedPlant P = pad_measurements(A, B, C, D, nmeas, ncon, pad);
  const auto n = static_cast<fint>(A.rows()), m = static_cast<fint>(P.B.cols()),
             np = static_cast<fint>(P.C.rows()), nc = static_cast<fint>(ncon),
             nm = static_cast<fint>(nmeas + pad);
  const fint q = std::max({m - nc, nc, np - nm, nm});
  const fint ldwork = sb10fd_workspace(n, q);
  HinfControllerMatrices K{Matrix(n, n), Matrix(n, nm), Matrix(nc, n), Matrix(nc, nm)};
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<fint> iwork(static_cast<std::size_t>(std::max(2 * std::max({n, q}), n * n)));
  std::vector<fortran::flogical> bwork(static_cast<std::size_t>(2 * n));
  double rcond[4];
  const double tol = 0.0;  // SB10FD's default sqrt(eps) for the D12/D21 normalization
  fint info = 0;
  {
    const auto lock = fortran::lock_static_state();
    fortran::clear_argument_error();
    sb10fd_(&n, &m, &np, &nc, &nm, &gamma, P.A.data(), &n, P.B.data(), &n, P.C.data(), &np,
            P.D.data(), &np, K.Ak.data(), &n, K.Bk.data(), &n, K.Ck.data(), &nc, K.Dk.data(), &nc,
            rcond, &tol, iwork.data(), dwork.data(), &ldwork, bwork.data(), &info);
    fortran::check_argument_error("SB10FD", info);
  }
  if (info != 0) return {std::nullopt, int(info), sb10fd_reason(info)};
  // The gains on the padding measurements y_e are zero in exact arithmetic: drop them.
  K.Bk = K.Bk.leftCols(nmeas).eval();
  K.Dk = K.Dk.leftCols(nmeas).eval();
  if (!linalg_detail::all_finite(K))
    return {std::nullopt, 0, "SB10FD returned a non-finite controller"};
  return {std::move(K), 0, ""};
}

HinfCentralResult discrete_hinf_central_controller(const Matrix& A, const Matrix& B,
                                                   const Matrix& C, const Matrix& D,
                                                   Eigen::Index nmeas, Eigen::Index ncon,
                                                   double gamma) {
  linalg_detail::require_generalized_plant("discrete_hinf_central_controller", A, B, C, D, nmeas,
                                           ncon, /*square_blocks=*/true);
  const auto n = static_cast<fint>(A.rows()), m = static_cast<fint>(B.cols()),
             np = static_cast<fint>(C.rows()), nc = static_cast<fint>(ncon),
             nm = static_cast<fint>(nmeas);
  const fint q = std::max({m - nc, nc, np - nm, nm});
  const fint ldwork = sb10dd_workspace(n, m, q);
  HinfControllerMatrices K{Matrix(n, n), Matrix(n, nm), Matrix(nc, n), Matrix(nc, nm)};
  Matrix X(n, n), Z(n, n);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<fint> iwork(
      static_cast<std::size_t>(std::max({2 * std::max(nc, n), m, nc + nm, n * n})));
  std::vector<fortran::flogical> bwork(static_cast<std::size_t>(2 * n));
  double rcond[8];
  const double tol = 0.0;  // SB10DD's default 1000·eps for the rank decisions
  fint info = 0;
  const auto lock = fortran::lock_static_state();  // SB10DD reaches DLACON and MB02PD
  fortran::clear_argument_error();
  sb10dd_(&n, &m, &np, &nc, &nm, &gamma, A.data(), &n, B.data(), &n, C.data(), &np, D.data(), &np,
          K.Ak.data(), &n, K.Bk.data(), &n, K.Ck.data(), &nc, K.Dk.data(), &nc, X.data(), &n,
          Z.data(), &n, rcond, &tol, iwork.data(), dwork.data(), &ldwork, bwork.data(), &info);
  fortran::check_argument_error("SB10DD", info);
  if (info != 0) return {std::nullopt, int(info), sb10dd_reason(info)};
  if (!linalg_detail::all_finite(K))
    return {std::nullopt, 0, "SB10DD returned a non-finite controller"};
  return {std::move(K), 0, ""};
}

}  // namespace quell
