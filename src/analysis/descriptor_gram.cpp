// Gramians of a descriptor model by the generalized Lyapunov equations (Stykel, "Gramian-based
// model reduction for descriptor systems", Math. Control Signals Systems 16, 2004, §3 for the
// proper case with E invertible), solved by SLICOT SG03AD (quell::glyap / dglyap), or as Cholesky
// factors by SLICOT SG03BD (quell::glyapchol / dglyapchol).
#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "quell/analysis/descriptor_analysis.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/generalized_lyap.hpp"

namespace quell {
namespace {

// The finite poles must be stable and there must be no infinite one.
void require_stable_pencil(const DescriptorSystem& sys) {
  const GeneralizedEigenvalues lambda = poles(sys);
  require<NumericalError>(lambda.infinite == 0,
                          "gram: E is singular ({} infinite poles): the Gramians of the explicit "
                          "model do not exist",
                          lambda.infinite);
  for (const Complex& l : lambda.finite) {
    const bool stable = sys.is_discrete() ? std::abs(l) < 1.0 : l.real() < 0.0;
    require<NumericalError>(stable, "gram: the descriptor model is not stable: pole {:.6g}{:+.6g}i",
                            l.real(), l.imag());
  }
}

}  // namespace

Matrix gram(const DescriptorSystem& sys, GramianType type) {
  require_stable_pencil(sys);
  const bool discrete = sys.is_discrete();
  if (type == GramianType::controllability) {
    const Matrix Q = sys.B() * sys.B().transpose();
    return (discrete ? dglyap(sys.A(), sys.E(), Q) : glyap(sys.A(), sys.E(), Q)).X;
  }
  // The dual pencil (Aᵀ, Eᵀ) with CᵀC gives Y; the explicit model's Gramian is Eᵀ Y E.
  const Matrix Q = sys.C().transpose() * sys.C();
  const Matrix At = sys.A().transpose(), Et = sys.E().transpose();
  const Matrix Y = (discrete ? dglyap(At, Et, Q) : glyap(At, Et, Q)).X;
  const Matrix Wo = Et * Y * sys.E();
  return 0.5 * (Wo + Wo.transpose());
}

Matrix gram_factor(const DescriptorSystem& sys, GramianType type) {
  require_stable_pencil(sys);
  const auto factor = [&](const Matrix& A, const Matrix& E, const Matrix& B) {
    return (sys.is_discrete() ? dglyapchol(A, E, B) : glyapchol(A, E, B)).R;
  };
  if (type == GramianType::controllability) return factor(sys.A(), sys.E(), sys.B());
  // Y = Sᵀ S from the dual pencil; Wo = Eᵀ Y E = (S E)ᵀ (S E) = Rᵀ R with S E = Q R.
  const Matrix SE = factor(sys.A().transpose(), sys.E().transpose(), sys.C().transpose()) * sys.E();
  Matrix R = SE.householderQr().matrixQR().triangularView<Eigen::Upper>();
  for (Eigen::Index i = 0; i < R.rows(); ++i)
    if (R(i, i) < 0.0) R.row(i) *= -1.0;  // Rᵀ R is unchanged by the row's sign
  return R;
}

}  // namespace quell
