// Feedback connection (MATLAB feedback(sys1, sys2, feedin, feedout, sign)). With the selections
// E (m1 × |feedin|, u1 = v + s·E y2) and F (|feedout| × p1, u2 = F y1), eliminating the algebraic
// loop y1 = C1 x1 + D1 u1 gives, with L = I − s·D1 E D2 F and x = [x1; x2]:
//   y1 = Cy x + Dy v,          Cy = L⁻¹ [C1  s·D1 E C2],  Dy = L⁻¹ D1,
//   u1 = Cu x + Du v,          Cu = s·E ([0 C2] + D2 F Cy),  Du = I + s·E D2 F Dy,
//   x' = (blkdiag(A1, A2) + [B1; 0] Cu + [0; B2 F] Cy) x + ([B1; 0] Du + [0; B2 F] Dy) v.
// See Zhou, Doyle & Glover, "Robust and Optimal Control", §3.6 (well-posedness: L invertible).
#include <Eigen/LU>
#include <algorithm>
#include <numeric>

#include "lti/model_assembly.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

// The reciprocal condition number of L below which the loop counts as algebraically singular:
// the closed-loop D would carry fewer than ~4 correct digits.
constexpr double kLoopRcond = 1e-12;

// The count × size matrix that picks entries `channels` of a size-vector (0-based, distinct).
Matrix selection(const std::vector<Index>& channels, Index size, const char* what) {
  Matrix S = Matrix::Zero(std::ssize(channels), size);
  for (Index i = 0; i < std::ssize(channels); ++i) {
    const Index c = channels[i];
    require(c >= 0 && c < size, "feedback: {} channel {} is out of range [0, {})", what, c, size);
    require(S.col(c).sum() == 0.0, "feedback: {} channel {} is repeated", what, c);
    S(i, c) = 1.0;
  }
  return S;
}

std::vector<Index> all_channels(Index count) {
  std::vector<Index> channels(count);
  std::iota(channels.begin(), channels.end(), Index{0});
  return channels;
}

// L⁻¹ X; an X without columns (a static gain has no states) or rows gives the empty result
// directly: Eigen's triangular solve binds a reference to X(0, 0), undefined for an empty X
// (UndefinedBehaviorSanitizer: "reference binding to null pointer" in PartialPivLU::solve).
Matrix solved(const Eigen::PartialPivLU<Matrix>& L, const Matrix& X) {
  if (X.size() == 0) return Matrix(X.rows(), X.cols());
  return L.solve(X);
}

}  // namespace

StateSpace feedback(const StateSpace& sys1, const StateSpace& sys2,
                    const std::vector<Index>& feedin, const std::vector<Index>& feedout, int sign) {
  require(sign == 1 || sign == -1, "feedback: sign must be +1 or −1, got {}", sign);
  require(sys2.ny() == std::ssize(feedin) && sys2.nu() == std::ssize(feedout),
          "feedback: sys2 must have {} outputs (one per feedin channel) and {} inputs (one per "
          "feedout channel), got {} outputs and {} inputs",
          feedin.size(), feedout.size(), sys2.ny(), sys2.nu());
  const double Ts = detail::common_sample_time(sys1, sys2, "feedback");
  const Matrix E = selection(feedin, sys1.nu(), "feedin").transpose();
  const Matrix F = selection(feedout, sys1.ny(), "feedout");
  const double s = sign;
  const Index n1 = sys1.nx(), n2 = sys2.nx(), n = n1 + n2, p1 = sys1.ny(), m1 = sys1.nu();

  const Eigen::PartialPivLU<Matrix> L(Matrix::Identity(p1, p1) - s * sys1.D() * E * sys2.D() * F);
  require<NumericalError>(
      p1 == 0 || L.rcond() > kLoopRcond,
      "feedback: the algebraic loop is singular: I − sign·D1·D2 has reciprocal condition {:.3g} "
      "(threshold {:g})",
      L.rcond(), kLoopRcond);
  Matrix C_loop(p1, n);
  C_loop << sys1.C(), s * sys1.D() * E * sys2.C();
  const Matrix Cy = solved(L, C_loop), Dy = solved(L, sys1.D());
  Matrix C2_padded = Matrix::Zero(sys2.ny(), n);
  C2_padded.rightCols(n2) = sys2.C();
  const Matrix Cu = s * E * (C2_padded + sys2.D() * F * Cy);
  const Matrix Du = Matrix::Identity(m1, m1) + s * E * sys2.D() * F * Dy;

  Matrix B1_padded = Matrix::Zero(n, m1), B2F_padded = Matrix::Zero(n, p1);
  B1_padded.topRows(n1) = sys1.B();
  B2F_padded.bottomRows(n2) = sys2.B() * F;
  Matrix A = detail::block_diagonal(sys1.A(), sys2.A()) + B1_padded * Cu + B2F_padded * Cy;
  Matrix B = B1_padded * Du + B2F_padded * Dy;
  const StateSpace sys(std::move(A), std::move(B), Cy, Dy, Ts);
  return detail::named(sys, sys1.input_names(), sys1.output_names(),
                       detail::joined_names(sys1.state_names(), sys2.state_names(), "x"));
}

StateSpace feedback(const StateSpace& sys1, const StateSpace& sys2, int sign) {
  return feedback(sys1, sys2, all_channels(sys1.nu()), all_channels(sys1.ny()), sign);
}

}  // namespace quell
