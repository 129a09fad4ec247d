// The BMDC procedure of the thesis (sections 3.4, 3.8, 3.10): G = G_rigid + G_osc (rigid_split),
// G_osc balanced (balreal, square-root method) and reduced by state elimination (modred:
// truncation, or singular perturbation = matched DC gain, eq. 3-46), G_rigid re-attached; and the
// thesis's modal truncation. The errors are computed on the error system G_osc − G_osc,red (its
// H∞ norm by norm_hinf_difference, which does not form it).
#include "quell/reduction/reduce.hpp"

#include <algorithm>
#include <numeric>
#include <string_view>

#include "quell/analysis/modal_solve.hpp"
#include "quell/analysis/norm_hinf_difference.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/base/error.hpp"
#include "quell/reduction/balred.hpp"
#include "quell/reduction/modal_truncation.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// G(0) = D − C A⁻¹ B of a stable model (quell::dcgain also looks for poles at 0, an O(n³)
// eigenvalue problem that the stable parts here do not need).
// G(0) of a stable model (A nonsingular), block by block for a modal A.
Matrix static_gain(const StateSpace& stable) {
  if (stable.nx() == 0) return stable.D();
  return stable.D() - stable.C() * solve_state_matrix(stable.A(), stable.B()).X;
}

// A figure of the error that cannot be computed is a warning and no value, never the failure of
// the reduction (the reduced model is the result; its error figures are a report on it).
template <class Figure>
std::optional<double> error_figure(std::string_view name, Figure figure,
                                   std::vector<std::string>& warnings) {
  try {
    return figure();
  } catch (const NumericalError& error) {
    warnings.push_back(fmt::format("the {} could not be computed: {}", name, error.what()));
    return std::nullopt;
  }
}

// The DC-gain error error_dc(G_osc(0)) relative to the oscillatory part's largest DC gain, and
// the H∞ norm of the error system, hinf_error(), when asked for.
template <class DcError, class HinfError>
void measure_errors(const StateSpace& oscillatory, DcError error_dc, HinfError hinf_error,
                    const ReductionOptions& options, ReductionResult& result) {
  result.dc_gain_error = error_figure(
      "DC gain error",
      [&] {
        const Matrix full = static_gain(oscillatory);
        const double scale = full.cwiseAbs().maxCoeff();
        const double difference = error_dc(full).cwiseAbs().maxCoeff();
        return scale > 0.0 ? difference / scale : difference;
      },
      result.warnings);
  if (options.compute_hinf_error)
    result.hinf_error = error_figure(
        "H-infinity error", [&] { return hinf_error().value; }, result.warnings);
}

void check_options(const StateSpace& sys, const ReductionOptions& options, Index rigid_states) {
  require(options.order.has_value() != options.tol.has_value(),
          "reduce: give exactly one of an order and a tolerance");
  require(!options.tol || options.method != ReductionMethod::modal,
          "reduce: modal truncation takes an order, not a tolerance");
  if (!options.order) return;
  require(*options.order <= sys.nx(), "reduce: order {} is larger than the model ({} states)",
          *options.order, sys.nx());
  require(*options.order >= rigid_states,
          "reduce: order {} is smaller than the rigid part ({} states); ask for at least {}",
          *options.order, rigid_states, rigid_states);
}

void note_rounding(ReductionResult& result) {
  if (result.rounded_from)
    result.warnings.push_back(fmt::format(
        "order {} would split a complex pair of poles (one lightly damped mode); rounded up to {}",
        *result.rounded_from, result.order));
}

ReductionResult balanced_reduction(const StateSpace& sys, const ReductionOptions& options,
                                   RigidSplit split) {
  const Index rigid_states = split.rigid.nx();
  const BalancedReduction b = balred(
      split.oscillatory,
      {.method = options.method == ReductionMethod::match_dc ? ModredMethod::match_dc
                                                             : ModredMethod::truncate,
       .order = options.order ? std::optional<Index>(*options.order - rigid_states) : std::nullopt,
       .tol = options.tol,
       .gram_method = options.gram_method});
  std::vector<std::string> warnings = split.warnings;
  const Index asked = b.order.rounded_from.value_or(b.order.order);
  if (options.order && *options.order - rigid_states > b.minimal_order)
    warnings.push_back(fmt::format(
        "the oscillatory part has only {} states with a nonzero Hankel "
        "singular value (of {}); order {} is reduced to {}",
        b.minimal_order, split.oscillatory.nx(), *options.order, b.minimal_order + rigid_states));
  StateSpace reattached = reattach(split, b.sys).with_signals_of(sys);
  ReductionResult result{.sys = std::move(reattached),
                         .order = rigid_states + b.order.order,
                         .split = std::move(split),
                         .warnings = std::move(warnings)};
  if (b.order.rounded_from) result.rounded_from = asked + rigid_states;
  result.hsv = b.hsv;
  result.error_bound = b.error_bound;
  // The split moved into the result: its oscillatory part is measured there, not copied.
  const StateSpace& oscillatory = result.split.oscillatory;
  measure_errors(
      oscillatory, [&](const Matrix& full) { return Matrix(full - static_gain(b.sys)); },
      [&] { return norm_hinf_difference(oscillatory, b.sys); }, options, result);
  note_rounding(result);
  return result;
}

ReductionResult modal_reduction(const StateSpace& sys, const ReductionOptions& options,
                                RigidSplit split) {
  const auto blocks = modal_blocks(sys.A());
  Index modes = 0, kept = 0;
  while (kept < *options.order) kept += (*blocks)[static_cast<std::size_t>(modes++)];
  for (const Index mode : split.rigid_modes)
    require(mode <= modes,
            "reduce: order {} drops rigid or unstable mode {} (modal truncation keeps the "
            "first modes; the rigid part has no finite error)",
            *options.order, mode);
  std::vector<std::string> warnings = split.warnings;
  ReductionResult result{.sys = modal_truncation(sys, modes),
                         .order = kept,
                         .split = std::move(split),
                         .warnings = std::move(warnings)};
  if (kept != *options.order) result.rounded_from = *options.order;
  std::vector<Index> dropped(static_cast<std::size_t>(sys.nx() - kept));
  std::iota(dropped.begin(), dropped.end(), kept);
  const StateSpace error(sys.A()(dropped, dropped), sys.B()(dropped, Eigen::all),
                         sys.C()(Eigen::all, dropped), Matrix::Zero(sys.ny(), sys.nu()));
  measure_errors(
      result.split.oscillatory, [&](const Matrix&) { return static_gain(error); },
      [&] { return norm_hinf(error); }, options, result);
  note_rounding(result);
  return result;
}

}  // namespace

ReductionResult reduce(const StateSpace& sys, const ReductionOptions& options) {
  RigidSplit split = rigid_split(sys, options.rigid);
  require(split.oscillatory.nx() > 0,
          "reduce: the model has no stable part: all its {} modes are rigid",
          split.rigid_modes.size());
  check_options(sys, options, split.rigid.nx());
  if (options.method == ReductionMethod::modal)
    return modal_reduction(sys, options, std::move(split));
  return balanced_reduction(sys, options, std::move(split));
}

}  // namespace quell
