// Robust stability of an uncertain model array (MATLAB robstab on a uss array): each member's
// loop at its nominal values judged by its poles first, robstab (Packard & Doyle, Automatica 29,
// 1993, §10) for the stable ones, the worst member and the array's margin the least of theirs.
#include "quell/robust/robstab_array.hpp"

#include <algorithm>

#include "quell/analysis/poles.hpp"
#include "robust/array_members.hpp"
#include "robust/negative_feedback_loop.hpp"

namespace quell {
namespace {

MemberRobustStability member_stability(const UncertainModel& plant, const StateSpace& K,
                                       const RobstabOptions& options) {
  const StateSpace loop =
      robust_detail::negative_feedback_loop(evaluate(plant, nominal_values(plant)), K);
  MemberRobustStability m{.rightmost_pole = rightmost_pole(loop)};
  if (stability(loop) == Stability::stable) m.robust = robstab(plant, K, options);
  return m;
}

// True when member a has less margin than member b (ArrayRobustStability::worst).
bool less_margin(const MemberRobustStability& a, const MemberRobustStability& b) {
  if (!a.robust || !b.robust)
    return !a.robust && (b.robust || a.rightmost_pole.real() > b.rightmost_pole.real());
  const RobustStabilityMargin &x = a.robust->margin, &y = b.robust->margin;
  return x.lower < y.lower || (x.lower == y.lower && x.upper < y.upper);
}

}  // namespace

ArrayRobustStability robstab(const UncertainModelArray& array, const StateSpace& K,
                             const RobstabOptions& options, int threads) {
  robust_detail::check_array_controller("robstab", array, K);
  ArrayRobustStability r;
  r.members = robust_detail::analyse_members<MemberRobustStability>(
      "robstab", array.members.size(), threads,
      [&](std::size_t i) { return member_stability(array.members[i], K, options); });
  r.worst = std::size_t(std::min_element(r.members.begin(), r.members.end(), less_margin) -
                        r.members.begin());
  const MemberRobustStability& worst = r.members[r.worst];
  r.lower = worst.robust ? worst.robust->margin.lower : 0.0;
  r.upper = worst.robust ? worst.robust->margin.upper : 0.0;
  for (const MemberRobustStability& m : r.members)
    if (m.robust) r.upper = std::min(r.upper, m.robust->margin.upper);
  return r;
}

}  // namespace quell
