// Additive rigid/oscillatory split, G = G_rigid + G_osc: with A block diagonal (modal) the split
// is a selection of diagonal blocks; a general A goes through an ordered Schur form and a
// Sylvester decoupling (SLICOT TB01KD, linalg's spectral_separation) (the thesis's BMDC,
// sections 3.8 and 3.10: "the full order model without the rigid modes was balanced ... the rigid
// modes were attached"). Unstable poles (Re λ > tol) join the rigid part, as MATLAB balred keeps
// the unstable part of G unreduced: the part that is split off and re-attached unchanged is every
// pole with Re λ ≥ −tol.
#include "quell/reduction/rigid_split.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numeric>

#include "quell/analysis/gram.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/spectral_separation.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// A mode closer than this factor to the tolerance (either side) is reported.
constexpr double kWarningFactor = 3.0;

struct Mode {
  Index start = 0;
  Index size = 0;
  double decay = 0.0;      // max |Re λ| of its poles, rad/s
  double growth = 0.0;     // max Re λ of its poles, rad/s (> 0: unstable)
  double magnitude = 0.0;  // max |λ|, rad/s
};

// The automatic rule: a mode whose poles all lie within tol of the imaginary axis (rigid), or
// one with a pole to the right of it (unstable: it has no Gramian and is kept unreduced).
bool automatically_rigid(const Mode& mode, double tol) {
  return mode.decay <= tol || mode.growth > tol;
}

std::vector<Mode> modes_of(const StateSpace& sys, const std::vector<Index>& blocks) {
  std::vector<Mode> modes;
  Index start = 0;
  for (const Index size : blocks) {
    const Matrix block = sys.A().block(start, start, size, size);
    const ComplexVector lambda =
        poles(StateSpace(block, Matrix(size, 0), Matrix(0, size), Matrix(0, 0)));
    modes.push_back({start, size, lambda.real().cwiseAbs().maxCoeff(), lambda.real().maxCoeff(),
                     lambda.cwiseAbs().maxCoeff()});
    start += size;
  }
  return modes;
}

Index parse_index(std::string_view text, std::string_view whole) {
  Index value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  require(error == std::errc() && end == text.data() + text.size() && !text.empty(),
          "rigid selection '{}': expected auto, a count N or a list of modes like 1,2,4", whole);
  return value;
}

// 0-based positions of the rigid modes, in mode order.
std::vector<Index> select(const std::vector<Mode>& modes, const RigidSelection& selection) {
  const Index count = std::ssize(modes);
  std::vector<Index> chosen;
  switch (selection.rule) {
    case RigidSelection::Rule::automatic:
      for (Index k = 0; k < count; ++k)
        if (automatically_rigid(modes[static_cast<std::size_t>(k)], selection.tol))
          chosen.push_back(k);
      break;
    case RigidSelection::Rule::count: {
      require(selection.count >= 0 && selection.count <= count,
              "rigid split: {} rigid modes requested, but the model has {} modes", selection.count,
              count);
      std::vector<Index> order(static_cast<std::size_t>(count));
      std::iota(order.begin(), order.end(), Index{0});
      std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
        return modes[static_cast<std::size_t>(a)].magnitude <
               modes[static_cast<std::size_t>(b)].magnitude;
      });
      chosen.assign(order.begin(), order.begin() + selection.count);
      break;
    }
    case RigidSelection::Rule::modes:
      for (const Index mode : selection.modes) {
        require(mode >= 1 && mode <= count, "rigid split: mode {} is outside 1..{}", mode, count);
        require(std::find(chosen.begin(), chosen.end(), mode - 1) == chosen.end(),
                "rigid split: mode {} is listed twice", mode);
        chosen.push_back(mode - 1);
      }
      break;
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

// Up to this many modes of one kind are reported one by one; more are one line (an 800-state
// model with ζ = 5e-5 has ~80 modes below a 1e-3 rad/s decay and an explicit rigid count of 0).
constexpr std::size_t kListedModes = 3;

// Modes of one verdict ("is taken as rigid, but ..."): one line each, or one for them all.
struct ModeReport {
  std::vector<std::size_t> modes;
  std::string verdict;  // what follows the mode and its figures
};

std::string describe_mode(const Mode& mode, std::size_t k) {
  return fmt::format("mode {} (|lambda| = {:.4g} rad/s, |Re lambda| = {:.3g})", k + 1,
                     mode.magnitude, mode.decay);
}

void report(const std::vector<Mode>& modes, const ModeReport& r,
            std::vector<std::string>& warnings) {
  if (r.modes.size() <= kListedModes) {
    for (const std::size_t k : r.modes)
      warnings.push_back(fmt::format("{} {}", describe_mode(modes[k], k), r.verdict));
    return;
  }
  const auto [decay_lo, decay_hi] = std::minmax_element(
      r.modes.begin(), r.modes.end(),
      [&](std::size_t a, std::size_t b) { return modes[a].decay < modes[b].decay; });
  const auto [size_lo, size_hi] = std::minmax_element(
      r.modes.begin(), r.modes.end(),
      [&](std::size_t a, std::size_t b) { return modes[a].magnitude < modes[b].magnitude; });
  warnings.push_back(fmt::format(
      "{} modes between mode {} and mode {} (|lambda| {:.4g} to {:.4g} rad/s, |Re lambda| {:.3g} "
      "to {:.3g}): each {}",
      r.modes.size(), r.modes.front() + 1, r.modes.back() + 1, modes[*size_lo].magnitude,
      modes[*size_hi].magnitude, modes[*decay_lo].decay, modes[*decay_hi].decay, r.verdict));
}

std::vector<std::string> warnings_for(const std::vector<Mode>& modes,
                                      const std::vector<Index>& chosen, double tol) {
  const auto taken = [](bool rigid) { return rigid ? "rigid" : "oscillatory"; };
  // [0]: taken as rigid, [1]: as oscillatory; against the rule, then near its tolerance.
  std::array<ModeReport, 2> against, near;
  for (std::size_t r = 0; r < 2; ++r) {
    against[r].verdict =
        fmt::format("is taken as {}, but the tolerance {:.3g} rad/s would make it {}",
                    taken(r == 0), tol, taken(r != 0));
    near[r].verdict =
        fmt::format("is within a factor {} of the rigid tolerance {:.3g} rad/s; taken as {}",
                    kWarningFactor, tol, taken(r == 0));
  }
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const Mode& mode = modes[k];
    const bool rigid = std::binary_search(chosen.begin(), chosen.end(), Index(k));
    const std::size_t side = rigid ? 0 : 1;
    if (rigid != automatically_rigid(mode, tol))
      against[side].modes.push_back(k);
    else if (mode.growth <= tol && mode.decay >= tol / kWarningFactor &&
             mode.decay <= tol * kWarningFactor)
      near[side].modes.push_back(k);
  }
  std::vector<std::string> warnings;
  for (const ModeReport& r : against) report(modes, r, warnings);
  for (const ModeReport& r : near) report(modes, r, warnings);
  return warnings;
}

StateSpace states_of(const StateSpace& sys, const std::vector<Index>& states, bool with_d) {
  std::vector<std::string> names;
  for (const Index k : states) names.push_back(sys.state_names()[static_cast<std::size_t>(k)]);
  const Matrix D = with_d ? sys.D() : Matrix(Matrix::Zero(sys.ny(), sys.nu()));
  return StateSpace(sys.A()(states, states), sys.B()(states, Eigen::all),
                    sys.C()(Eigen::all, states), D, sys.Ts())
      .with_state_names(names)
      .with_signals_of(sys);
}

// A general A: ordered Schur form and decoupling (TB01KD), the poles with Re λ < −tol in the
// oscillatory part, the others (rigid, or unstable) in the rigid part. A count of 0 needs no
// structure: the whole model is the oscillatory part.
RigidSplit general_split(const StateSpace& sys, const RigidSelection& selection) {
  if (selection.rule == RigidSelection::Rule::count && selection.count == 0) {
    std::vector<Index> all(static_cast<std::size_t>(sys.nx()));
    std::iota(all.begin(), all.end(), Index{0});
    return {StateSpace::gain(Matrix::Zero(sys.ny(), sys.nu())).with_signals_of(sys),
            sys,
            {},
            {},
            std::move(all),
            {}};
  }
  require(selection.rule == RigidSelection::Rule::automatic,
          "rigid split: a count (other than 0) or a list of modes needs a modal A (block diagonal "
          "with 1x1 and 2x2 blocks); this {}x{} A is not: use the automatic selection or 0",
          sys.nx(), sys.nx());
  const SpectralSeparation s = spectral_separation(sys.A(), sys.B(), sys.C(), -selection.tol);
  std::vector<std::string> warnings;
  for (const Complex lambda : s.eigenvalues) {
    const double decay = std::abs(lambda.real());
    if (lambda.real() <= selection.tol && decay >= selection.tol / kWarningFactor &&
        decay <= selection.tol * kWarningFactor)
      warnings.push_back(fmt::format(
          "pole {:.6g}{:+.6g}j (|Re| = {:.3g}) is within a factor {} of the rigid tolerance "
          "{:.3g} rad/s; taken as {}",
          lambda.real(), lambda.imag(), decay, kWarningFactor, selection.tol,
          lambda.real() < -selection.tol ? "oscillatory" : "rigid"));
  }
  const Index k = s.inside, r = sys.nx() - k;
  const StateSpace oscillatory(s.A.topLeftCorner(k, k), s.B.topRows(k), s.C.leftCols(k), sys.D());
  const StateSpace rigid(s.A.bottomRightCorner(r, r), s.B.bottomRows(r), s.C.rightCols(r),
                         Matrix::Zero(sys.ny(), sys.nu()));
  return {rigid.with_signals_of(sys), oscillatory.with_signals_of(sys), {}, {}, {}, warnings};
}

}  // namespace

RigidSelection RigidSelection::parse(std::string_view text) {
  if (text == "auto") return {};
  RigidSelection selection;
  if (text.find(',') == std::string_view::npos) {
    selection.rule = Rule::count;
    selection.count = parse_index(text, text);
    return selection;
  }
  selection.rule = Rule::modes;
  for (std::string_view rest = text; !rest.empty();) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    selection.modes.push_back(parse_index(item, text));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  return selection;
}

RigidSplit rigid_split(const StateSpace& sys, const RigidSelection& selection) {
  require(!sys.is_discrete(), "rigid split: the model must be continuous (Ts = {} given)",
          sys.Ts());
  require(std::isfinite(selection.tol) && selection.tol >= 0.0,
          "rigid split: tol must be finite and >= 0, got {}", selection.tol);
  const auto blocks = modal_blocks(sys.A());
  if (!blocks) return general_split(sys, selection);
  const std::vector<Mode> modes = modes_of(sys, *blocks);
  const std::vector<Index> chosen = select(modes, selection);
  RigidSplit split{StateSpace::gain(Matrix::Zero(sys.ny(), sys.nu())), sys, {}, {}, {}, {}};
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const bool rigid = std::binary_search(chosen.begin(), chosen.end(), Index(k));
    if (rigid) split.rigid_modes.push_back(Index(k) + 1);
    auto& states = rigid ? split.rigid_states : split.oscillatory_states;
    for (Index s = 0; s < modes[k].size; ++s) states.push_back(modes[k].start + s);
  }
  split.rigid = states_of(sys, split.rigid_states, false);
  // Without rigid modes the oscillatory part is sys itself, as initialized: no copy of its
  // matrices into a second model (n² entries copied and checked again).
  if (!split.rigid_states.empty())
    split.oscillatory = states_of(sys, split.oscillatory_states, true);
  split.warnings = warnings_for(modes, chosen, selection.tol);
  return split;
}

StateSpace reattach(const RigidSplit& split, const StateSpace& reduced) {
  return parallel(split.rigid, reduced).with_signals_of(split.oscillatory);
}

}  // namespace quell
