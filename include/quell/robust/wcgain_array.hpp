// Worst-case gain of a loop channel over an uncertain model array under one controller (MATLAB
// wcgain on a uss array: one bound per member and the worst), each member's by wcgain
// (wcgain.hpp; Zhou, Doyle & Glover 1996, Theorem 11.9).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/robust/uncertain_model_array.hpp"
#include "quell/robust/wcgain.hpp"

namespace quell {

struct MemberWorstCaseGain {
  std::optional<WorstCaseGain> gain;  // none when it could not be computed
  // Why not: the loop at the centres of the ranges is not stable (centre_unstable: its gain is
  // inf, that plant lies in the box), or the NumericalError of wcgain (a pole of the loop on the
  // axis at a grid frequency, mussv failing).
  std::string error;
  bool centre_unstable = false;
};

struct ArrayWorstCaseGain {
  std::vector<MemberWorstCaseGain> members;
  // The member whose loop at the centres is unstable, else one not computed, else the largest
  // lower bound; first by index.
  std::size_t worst = 0;
  // lower = max of the members' lowers (inf if a member's centre is unstable), upper = max of
  // their uppers (inf if a member was not computed).
  double lower = 0.0, upper = 0.0;
};

// wcgain(member, K, options) of every member, on `threads` threads (run_tasks; the result does
// not depend on it). Throws InvalidArgument as check(array), for K that does not fit the
// members or threads < 1, and as wcgain (K leaving no channel, the options) but not for a
// member whose loop at the centres is unstable.
ArrayWorstCaseGain wcgain(const UncertainModelArray& array, const StateSpace& K,
                          const WcgainOptions& options = {}, int threads = 1);

}  // namespace quell
