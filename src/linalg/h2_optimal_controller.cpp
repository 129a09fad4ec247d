// The H2-optimal controller through SLICOT SB10HD (continuous) and SB10ED (discrete): Zhou, Doyle
// & Glover, "Robust and Optimal Control", 1996, §14.5 (the two Riccati equations of the
// separation principle, after the D12/D21 normalization of SB10UD / SB10PD) and ch. 21, with
// their workspace bounds and their INFO in words.
#include "quell/linalg/h2_optimal_controller.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "fortran_static_state.hpp"
#include "generalized_plant_checks.hpp"

namespace quell {
namespace {

using fortran::fint;

H2ControllerResult continuous_failure(fint info) {
  switch (info) {
    case 1:
      return {std::nullopt, 1, true, "D12 is not of full column rank (SB10HD INFO = 1)"};
    case 2:
      return {std::nullopt, 2, true, "D21 is not of full row rank (SB10HD INFO = 2)"};
    case 3:
      return {std::nullopt, 3, true, "an SVD of D12 or D21 did not converge (SB10HD INFO = 3)"};
    case 4:
      return {std::nullopt, 4, false,
              "the X-Riccati equation has no stabilizing solution (SB10HD INFO = 4)"};
    case 5:
      return {std::nullopt, 5, false,
              "the Y-Riccati equation has no stabilizing solution (SB10HD INFO = 5)"};
    default:
      return {std::nullopt, int(info), false, fmt::format("SB10HD INFO = {}", info)};
  }
}

H2ControllerResult discrete_failure(fint info) {
  switch (info) {
    case 1:
      return {std::nullopt, 1, true,
              "[A - e^(jt) I, B2; C1, D12] is not of full column rank (SB10ED INFO = 1)"};
    case 2:
      return {std::nullopt, 2, true,
              "[A - e^(jt) I, B1; C2, D21] is not of full row rank (SB10ED INFO = 2)"};
    case 3:
      return {std::nullopt, 3, true, "D12 is not of full column rank (SB10ED INFO = 3)"};
    case 4:
      return {std::nullopt, 4, true, "D21 is not of full row rank (SB10ED INFO = 4)"};
    case 5:
      return {std::nullopt, 5, true, "an SVD did not converge (SB10ED INFO = 5)"};
    case 6:
      return {std::nullopt, 6, false, "the X-Riccati equation was not solved (SB10ED INFO = 6)"};
    case 7:
      return {std::nullopt, 7, false,
              "I + B2' X B2 is not positive definite or is singular (SB10ED INFO = 7)"};
    case 8:
      return {std::nullopt, 8, false, "the Y-Riccati equation was not solved (SB10ED INFO = 8)"};
    case 9:
      return {std::nullopt, 9, false,
              "I + C2 Y C2' is not positive definite or is singular (SB10ED INFO = 9)"};
    case 10:
      return {std::nullopt, 10, false, "I + DKhat D22 is singular (SB10ED INFO = 10)"};
    default:
      return {std::nullopt, int(info), false, fmt::format("SB10ED INFO = {}", info)};
  }
}

// The documented upper bounds of LDWORK (Q = max(M1, M2, NP1, NP2)).
fint sb10hd_workspace(fint n, fint q) {
  return 2 * q * (3 * q + 2 * n) +
         std::max({fint{1}, q * (q + std::max(n, fint{5}) + 1), n * (14 * n + 12 + 2 * q) + 5});
}

fint sb10ed_workspace(fint n, fint q) {
  return 2 * q * (3 * q + 2 * n) +
         std::max(
             {fint{1}, (n + q) * (n + q + 6), q * (q + std::max({n, q, fint{5}}) + 1),
              2 * n * n + std::max({fint{1}, 14 * n * n + 6 * n + std::max(14 * n + 23, 16 * n),
                                    q * (n + q + std::max(q, fint{3}))})});
}

}  // namespace

H2ControllerResult h2_optimal_controller(const Matrix& A, const Matrix& B, const Matrix& C,
                                         const Matrix& D, Eigen::Index nmeas, Eigen::Index ncon,
                                         double Ts) {
  linalg_detail::require_generalized_plant("h2_optimal_controller", A, B, C, D, nmeas, ncon,
                                           /*square_blocks=*/true);
  const bool discrete = Ts > 0.0;
  const auto n = static_cast<fint>(A.rows()), m = static_cast<fint>(B.cols()),
             np = static_cast<fint>(C.rows()), nc = static_cast<fint>(ncon),
             nm = static_cast<fint>(nmeas);
  const fint q = std::max({m - nc, nc, np - nm, nm});
  const fint ldwork = discrete ? sb10ed_workspace(n, q) : sb10hd_workspace(n, q);
  HinfControllerMatrices K{Matrix(n, n), Matrix(n, nm), Matrix(nc, n), Matrix(nc, nm)};
  Matrix workA = A;  // SB10ED uses A as workspace (and restores it)
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<fint> iwork(static_cast<std::size_t>(std::max({2 * nc, 2 * n, n * n, nm, 1})));
  std::vector<fortran::flogical> bwork(static_cast<std::size_t>(std::max(2 * n, 1)));
  double rcond[7];
  const double tol = 0.0;  // the routines' default sqrt(eps) for the normalizations
  fint info = 0;
  const auto lock = fortran::lock_static_state();  // SB10ED, SB10HD reach DLACON and MB02PD
  fortran::clear_argument_error();
  if (discrete) {
    sb10ed_(&n, &m, &np, &nc, &nm, workA.data(), &n, B.data(), &n, C.data(), &np, D.data(), &np,
            K.Ak.data(), &n, K.Bk.data(), &n, K.Ck.data(), &nc, K.Dk.data(), &nc, rcond, &tol,
            iwork.data(), dwork.data(), &ldwork, bwork.data(), &info);
    fortran::check_argument_error("SB10ED", info);
  } else {
    sb10hd_(&n, &m, &np, &nc, &nm, A.data(), &n, B.data(), &n, C.data(), &np, D.data(), &np,
            K.Ak.data(), &n, K.Bk.data(), &n, K.Ck.data(), &nc, K.Dk.data(), &nc, rcond, &tol,
            iwork.data(), dwork.data(), &ldwork, bwork.data(), &info);
    fortran::check_argument_error("SB10HD", info);
  }
  if (info != 0) return discrete ? discrete_failure(info) : continuous_failure(info);
  if (!linalg_detail::all_finite(K))
    return {std::nullopt, 0, false, "the H2 solve returned a non-finite controller"};
  return {std::move(K), 0, false, ""};
}

}  // namespace quell
