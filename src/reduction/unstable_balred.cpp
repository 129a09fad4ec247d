// Balanced reduction with the unstable part kept, the scheme of SLICOT AB09MD/AB09ND (A. Varga,
// "Model reduction software in the SLICOT library", in Applied and Computational Control,
// Signals, and Circuits, Kluwer, 2001) and of MATLAB balred: the additive decomposition by an
// ordered Schur form and a Sylvester decoupling (SLICOT TB01KD), balanced reduction of the stable
// part alone, the unstable part added back.
#include "quell/reduction/unstable_balred.hpp"

#include <algorithm>

#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/spectral_separation.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// Poles with Re λ ≥ −1e-10·max(1, ρ(A)) are unstable: quell::stability's relative tolerance at
// the largest pole. (‖A‖_F in its place made −0.29 the boundary of a ζ = 5e-5 modal model to
// 5e4 rad/s, which took 30 of its 42 lightly damped states for unstable.)
constexpr double kBoundaryTolerance = 1e-10;

}  // namespace

UnstableBalred balred_unstable(const StateSpace& sys, const BalredOptions& options) {
  require(!sys.is_discrete(), "balred: the unstable split needs a continuous model (Ts = {})",
          sys.Ts());
  const double radius = sys.nx() > 0 ? poles(sys).cwiseAbs().maxCoeff() : 0.0;
  const double boundary = kBoundaryTolerance * std::max(1.0, radius);
  const SpectralSeparation s = spectral_separation(sys.A(), sys.B(), sys.C(), -boundary);
  const Index k = s.inside, nu = sys.nx() - k;
  const StateSpace stable_part =
      StateSpace(s.A.topLeftCorner(k, k), s.B.topRows(k), s.C.leftCols(k), sys.D())
          .with_signals_of(sys);
  const StateSpace unstable = StateSpace(s.A.bottomRightCorner(nu, nu), s.B.bottomRows(nu),
                                         s.C.rightCols(nu), Matrix::Zero(sys.ny(), sys.nu()))
                                  .with_signals_of(sys);
  BalredOptions stable_options = options;
  if (options.order) {
    require(*options.order >= nu && *options.order <= sys.nx(),
            "balred: order {} is outside {}..{}: the model has {} unstable states (poles with "
            "Re >= {:.3g}), which are kept",
            *options.order, nu, sys.nx(), nu, -boundary);
    stable_options.order = *options.order - nu;
  }
  UnstableBalred r{.sys = unstable,
                   .unstable = unstable,
                   .stable_part = stable_part,
                   .stable = balred(stable_part, stable_options)};
  r.sys = parallel(unstable, r.stable.sys).with_signals_of(sys);
  return r;
}

}  // namespace quell
