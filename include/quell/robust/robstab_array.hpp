// Robust stability of an uncertain model array under one controller (MATLAB robstab on a uss
// array: one margin per member and the worst), each member's margin by robstab (robstab.hpp;
// Packard & Doyle, Automatica 29, 1993, §10): for what does not enter affinely, a grid or sample
// of the non-affine variables, and for plain plants a multi-model verification.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/uncertain_model_array.hpp"

namespace quell {

struct MemberRobustStability {
  // robstab of the member (a plain plant's: margin inf); none when its loop at the nominal
  // values is not stable (a result, not an exception).
  std::optional<PhysicalRobustStability> robust;
  // Of the loop at the nominal values (−inf for a loop without states).
  Complex rightmost_pole;
};

struct ArrayRobustStability {
  std::vector<MemberRobustStability> members;
  // The member of least margin: the one whose nominal loop is unstable with the rightmost pole
  // furthest right, else the least lower margin (of equal ones, the least upper), first by index.
  std::size_t worst = 0;
  // The array's margin: the minimum over the members of each bound (0 if a member is unstable).
  double lower = 0.0, upper = 0.0;
};

// robstab(member, K, options) of every member, the members on `threads` threads (run_tasks; the
// result does not depend on it). Throws InvalidArgument as check(array), for K that does not fit
// the members or threads < 1, and as robstab for a member (its K, options) but not for one whose
// loop at the nominal values is unstable.
ArrayRobustStability robstab(const UncertainModelArray& array, const StateSpace& K,
                             const RobstabOptions& options = {}, int threads = 1);

}  // namespace quell
