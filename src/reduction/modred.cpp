// State elimination (MATLAB modred): truncation, or singular perturbation with ẋ₂ = 0 (Liu &
// Anderson, "Singular perturbation approximation of balanced systems", Int. J. Control 50, 1989;
// thesis eq. 3-46), which keeps G(0) = D − C A⁻¹ B exactly.
#include "quell/reduction/modred.hpp"

#include <Eigen/LU>
#include <string>

#include "quell/base/error.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// Reciprocal condition number (1-norm estimate) below which A₂₂ counts as singular.
constexpr double kSingularRcond = 1e-14;

// The kept (0-based) states, in order, after checking `eliminate`.
std::vector<Index> kept_states(Index n, const std::vector<Index>& eliminate) {
  std::vector<bool> removed(static_cast<std::size_t>(n), false);
  for (const Index k : eliminate) {
    require(k >= 0 && k < n, "modred: state {} to eliminate is outside 0..{}", k, n - 1);
    require(!removed[static_cast<std::size_t>(k)], "modred: state {} is listed twice", k);
    removed[static_cast<std::size_t>(k)] = true;
  }
  std::vector<Index> kept;
  for (Index k = 0; k < n; ++k)
    if (!removed[static_cast<std::size_t>(k)]) kept.push_back(k);
  return kept;
}

std::vector<std::string> names_of(const std::vector<std::string>& names,
                                  const std::vector<Index>& states) {
  std::vector<std::string> picked;
  for (const Index k : states) picked.push_back(names[static_cast<std::size_t>(k)]);
  return picked;
}

}  // namespace

StateSpace modred(const StateSpace& sys, const std::vector<Index>& eliminate, ModredMethod method) {
  const std::vector<Index> keep = kept_states(sys.nx(), eliminate);
  const std::vector<Index>& drop = eliminate;
  const Matrix& A = sys.A();
  const Matrix A11 = A(keep, keep);
  const Matrix B1 = sys.B()(keep, Eigen::all);
  const Matrix C1 = sys.C()(Eigen::all, keep);
  StateSpace reduced(A11, B1, C1, sys.D(), sys.Ts());
  if (method == ModredMethod::match_dc && !drop.empty()) {
    require(!sys.is_discrete(), "modred: match_dc needs a continuous model (Ts = {} given)",
            sys.Ts());
    const Eigen::PartialPivLU<Matrix> A22(A(drop, drop));
    const double rcond = A22.rcond();
    require<NumericalError>(rcond > kSingularRcond,
                            "modred: match_dc needs a nonsingular A22 (the {} eliminated states), "
                            "but its reciprocal condition number is {:.3g} (a pole at or near 0 "
                            "among them)",
                            drop.size(), rcond);
    const Matrix X = A22.solve(A(drop, keep));              // A₂₂⁻¹A₂₁
    const Matrix Y = A22.solve(sys.B()(drop, Eigen::all));  // A₂₂⁻¹B₂
    const Matrix A12 = A(keep, drop);
    const Matrix C2 = sys.C()(Eigen::all, drop);
    reduced = StateSpace(A11 - A12 * X, B1 - A12 * Y, C1 - C2 * X, sys.D() - C2 * Y);
  }
  return reduced.with_state_names(names_of(sys.state_names(), keep)).with_signals_of(sys);
}

}  // namespace quell
