// H∞ norm: the certified modal search (modal_hinf_norm.cpp) when A is block diagonal (for the
// norm of a difference G − G_r, on the blocks of G and the dense A_r side by side); otherwise
// +inf (at the offending pole's frequency) unless the model is stable by the tolerance of
// quell/analysis/poles.hpp, else the L∞ norm by SLICOT AB13DD (Bruinsma & Steinbuch 1990), or by
// quell's level-set iteration where AB13DD fails, through quell::linf_norm.
#include <limits>

#include "least_stable_pole.hpp"
#include "modal_hinf_norm.hpp"
#include "quell/analysis/norm_hinf_difference.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/linf_norm.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {

HinfNorm norm_hinf(const StateSpace& sys, double tol) {
  require(tol >= 0.0 && tol < 1.0, "norm_hinf: tol must be in [0, 1), got {}", tol);
  if (const auto modal = detail::modal_hinf_norm(sys, tol)) return *modal;
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (stability(sys) != Stability::stable) {
    const auto worst = detail::least_stable_pole(sys, poles(sys));
    return {inf, worst.frequency, inf, HinfMethod::unstable};
  }
  const PeakGain peak = linf_norm(sys.A(), sys.B(), sys.C(), sys.D(), sys.Ts(), tol);
  return {peak.value, peak.frequency, peak.value * (1 + 2 * tol),
          peak.method == PeakGainMethod::ab13dd ? HinfMethod::ab13dd : HinfMethod::level_set};
}

HinfNorm norm_hinf_difference(const StateSpace& sys, const StateSpace& reduced, double tol) {
  require(tol >= 0.0 && tol < 1.0, "norm_hinf_difference: tol must be in [0, 1), got {}", tol);
  require(sys.ny() == reduced.ny() && sys.nu() == reduced.nu(),
          "norm_hinf_difference: sys has {} outputs and {} inputs, reduced {} and {}: expected "
          "the same",
          sys.ny(), sys.nu(), reduced.ny(), reduced.nu());
  require(sys.Ts() == reduced.Ts(), "norm_hinf_difference: sys has Ts = {}, reduced Ts = {}",
          sys.Ts(), reduced.Ts());
  if (const auto modal = detail::modal_hinf_norm_of_difference(sys, reduced, tol)) return *modal;
  const StateSpace negated(reduced.A(), reduced.B(), -reduced.C(), -reduced.D(), reduced.Ts());
  return norm_hinf(parallel(sys, negated), tol);
}

const char* to_string(HinfMethod method) {
  switch (method) {
    case HinfMethod::unstable:
      return "unstable";
    case HinfMethod::modal_grid:
      return "modal_grid";
    case HinfMethod::ab13dd:
      return "ab13dd";
    case HinfMethod::level_set:
      return "level_set";
  }
  return "unknown";
}

}  // namespace quell
