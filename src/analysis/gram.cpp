// Gramians of a stable model (MATLAB gram): Wc from A Wc + Wc Aᵀ + B Bᵀ = 0 and Wo from
// Aᵀ Wo + Wo A + Cᵀ C = 0, or the Stein equations A Wc Aᵀ − Wc + B Bᵀ = 0 and
// Aᵀ Wo A − Wo + Cᵀ C = 0 in discrete time, by quell::lyap / quell::dlyap (SLICOT SB03MD), or
// for a block-diagonal A block by block (modal_lyapunov.cpp, Bartels & Stewart reduced to
// independent blocks).
#include "quell/analysis/gram.hpp"

#include <string>

#include "least_stable_pole.hpp"
#include "modal_lyapunov.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/lyap.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

void throw_not_stable(Stability s, Complex pole) {
  const std::string where = pole.imag() == 0.0
                                ? fmt::format("{:.6g}", pole.real())
                                : fmt::format("{:.6g}±{:.6g}j", pole.real(), std::abs(pole.imag()));
  throw InvalidArgument(
      fmt::format("gram: the model must be stable, but it is {}: pole {} is {}", to_string(s),
                  where, s == Stability::marginal ? "on the stability boundary" : "unstable"));
}

void require_stable(const StateSpace& sys) {
  const Stability s = stability(sys);
  if (s != Stability::stable) throw_not_stable(s, detail::least_stable_pole(sys, poles(sys)).pole);
}

// The model of one diagonal block of A alone (no inputs, no outputs).
StateSpace block_model(const StateSpace& sys, Index start, Index size) {
  return StateSpace(sys.A().block(start, start, size, size), Matrix(size, 0), Matrix(0, size),
                    Matrix(0, 0), sys.Ts());
}

// Stability of a block-diagonal model: that of its least stable block (an unstable block is
// reported before a marginal one), in O(n).
void require_stable_blocks(const StateSpace& sys, const std::vector<Index>& blocks) {
  for (const Stability kind : {Stability::unstable, Stability::marginal}) {
    Index start = 0;
    for (const Index size : blocks) {
      const StateSpace block = block_model(sys, start, size);
      if (stability(block) == kind)
        throw_not_stable(kind, detail::least_stable_pole(block, poles(block)).pole);
      start += size;
    }
  }
}

}  // namespace

Matrix gram(const StateSpace& sys, GramianType type, GramMethod method) {
  const std::optional<std::vector<Index>> blocks =
      method == GramMethod::dense ? std::nullopt : modal_blocks(sys.A());
  require(method != GramMethod::modal || blocks.has_value(),
          "gram: method modal needs a block-diagonal A (1x1 and 2x2 blocks, exact zeros "
          "elsewhere), but the {}x{} A has entries outside such blocks",
          sys.nx(), sys.nx());
  const bool controllability = type == GramianType::controllability;
  if (blocks) {
    require_stable_blocks(sys, *blocks);
    const Matrix F = controllability ? sys.B() : Matrix(sys.C().transpose());
    return detail::modal_lyapunov(sys.A(), *blocks, F, sys.is_discrete(), !controllability);
  }
  require_stable(sys);
  const Matrix A = controllability ? sys.A() : Matrix(sys.A().transpose());
  const Matrix Q = controllability ? Matrix(sys.B() * sys.B().transpose())
                                   : Matrix(sys.C().transpose() * sys.C());
  return sys.is_discrete() ? dlyap(A, Q).X : lyap(A, Q).X;
}

}  // namespace quell
