// Additive split of a model into its rigid (marginally stable) and oscillatory (stable) parts,
// G = G_rigid + G_osc: the first step of the thesis's BMDC procedure (sections 3.8, 3.10), where
// only the oscillatory part is balanced and reduced and the rigid part is re-attached.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "quell/lti/state_space.hpp"

namespace quell {

// Which modes are rigid. A "mode" is a diagonal block of a modal A (quell::modal_blocks: a 2×2
// block [0 1; −ω² −2ζω], or a 1×1 block), numbered from 1 in state order.
struct RigidSelection {
  enum class Rule {
    automatic,  // every mode whose poles all have |Re λ| ≤ tol, and every unstable one (a
                // pole with Re λ > tol: kept unreduced, as MATLAB balred keeps the unstable part)
    count,      // the `count` modes nearest the origin (by max |λ| of the block)
    modes       // the listed modes
  };
  Rule rule = Rule::automatic;
  double tol = 1e-3;  // rad/s: time constants ≥ 1000 s count as rigid
  Eigen::Index count = 0;
  std::vector<Eigen::Index> modes;  // 1-based

  // "auto", a count "3", or a list "1,2,4"; throws InvalidArgument naming the text.
  static RigidSelection parse(std::string_view text);
};

struct RigidSplit {
  StateSpace rigid;        // the rigid (and unstable) modes' states (in mode order), D = 0
  StateSpace oscillatory;  // the other states (in order), with D
  std::vector<Eigen::Index> rigid_modes;         // 1-based mode numbers
  std::vector<Eigen::Index> rigid_states;        // 0-based states of `rigid` in the input model
  std::vector<Eigen::Index> oscillatory_states;  // 0-based states of `oscillatory`
  // A mode within a factor 10 of the automatic tolerance (either side), or a listed mode that the
  // tolerance would classify differently; the CLI prints them on stderr.
  std::vector<std::string> warnings;
};

// Needs a continuous model; counts other than 0 and lists need a modal A (quell::modal_blocks;
// a count of 0 on a general A makes the whole model the oscillatory part). Throws
// InvalidArgument otherwise, for a mode number out of range or repeated, a count larger than the
// number of modes or tol < 0; NumericalError when TB01KD cannot decouple the parts. With the
// automatic rule the oscillatory part is stable (every pole Re λ < −tol) and `rigid` holds the
// rigid and the unstable poles (general A: the poles with Re λ ≥ −tol, in TB01KD's order).
RigidSplit rigid_split(const StateSpace& sys, const RigidSelection& selection);

// G_rigid + reduced: the rigid states first, then the reduced model's (thesis Appendices L, M),
// with the signals of `split.oscillatory`.
StateSpace reattach(const RigidSplit& split, const StateSpace& reduced);

}  // namespace quell
