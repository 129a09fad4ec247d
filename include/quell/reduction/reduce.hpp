// Model reduction of a flexible-structure model, the thesis's BMDC procedure (sections 3.4,
// 3.8–3.11): split off the rigid modes, balance and reduce the oscillatory part (balanced
// truncation or matched DC gain), re-attach the rigid modes; or modal truncation (the thesis's
// "Truncated" model). Reports the a-priori bound and the actual errors.
//
//   const ReductionResult r = reduce(plant, {.method = ReductionMethod::match_dc, .order = 8});
//   r.sys         // 8 states: the rigid modes first, then the balanced ones
//   r.hinf_error  // ‖G_osc − G_osc,red‖∞ ≤ r.error_bound
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quell/analysis/gram.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/reduction/rigid_split.hpp"

namespace quell {

enum class ReductionMethod {
  match_dc,  // balanced singular perturbation (MATLAB balred 'MatchDC', thesis eq. 3-46)
  truncate,  // balanced truncation
  modal      // the first modes of the modal model (rigid ones included)
};

struct ReductionOptions {
  ReductionMethod method = ReductionMethod::match_dc;
  // The number of states of the reduced model, rigid states included (as MATLAB balred counts
  // the unstable part). Exactly one of order and tol must be given.
  std::optional<Eigen::Index> order;
  // Balanced methods only: the smallest order whose bound 2·Σ(discarded σ) ≤ tol.
  std::optional<double> tol;
  RigidSelection rigid;  // default: automatic, |Re λ| ≤ 1e-3 rad/s
  GramMethod gram_method = GramMethod::automatic;
  bool compute_hinf_error = true;  // ‖G_osc − G_osc,red‖∞ by quell::norm_hinf, O((n + r)³)
};

struct ReductionResult {
  StateSpace sys;          // signals of the input model
  Eigen::Index order = 0;  // sys.nx()
  // The order asked for (rigid states included) when it split a complex pair (balanced
  // methods) or a 2×2 block (modal) and was rounded up.
  std::optional<Eigen::Index> rounded_from;
  Vector hsv;  // Hankel singular values of the oscillatory part (balanced methods)
  std::optional<double> error_bound;  // 2·Σ discarded σ (balanced methods)
  // ‖G_osc − G_osc,red‖∞ when asked for and computed (a warning says why when it could not be).
  std::optional<double> hinf_error;
  // max |G_osc(0) − G_osc,red(0)| / max |G_osc(0)| (entries of the DC gain matrices; 0 when
  // G_osc(0) = 0): rounding level for match_dc. Nothing, with a warning, when it could not be
  // computed.
  std::optional<double> dc_gain_error;
  RigidSplit split;
  // of the split, of a rounded order, and of an error figure that could not be computed
  std::vector<std::string> warnings;
};

// An unstable plant is reduced as MATLAB balred reduces it: with the automatic rigid selection,
// the unstable poles (Re λ > rigid.tol) are split off with the rigid ones (G = G_kept + G_osc,
// a modal block selection or SLICOT TB01KD), only the stable G_osc is reduced, and G_kept is
// added back unchanged: every unstable pole is kept exactly, and error_bound, hinf_error and
// dc_gain_error are those of G_osc (‖G − G_r‖∞ = ‖G_osc − G_osc,r‖∞). The order counts them.
// Throws InvalidArgument when the order is larger than the model, smaller than the rigid part,
// neither or both of order/tol are given, tol is used with modal, the model has no stable part,
// or (modal) an order drops a rigid mode; NumericalError for a singular A₂₂ in match_dc. The
// model must be continuous with a modal A (quell::rigid_split).
ReductionResult reduce(const StateSpace& sys, const ReductionOptions& options);

}  // namespace quell
