// Worst-case gain over an uncertain model array (MATLAB wcgain on a uss array): each member's
// loop at the centres of its ranges judged by its poles first, wcgain (Zhou, Doyle & Glover 1996,
// Theorem 11.9) for the stable ones, the worst member and the array's bounds the largest.
#include "quell/robust/wcgain_array.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <utility>

#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "robust/array_members.hpp"
#include "robust/negative_feedback_loop.hpp"

namespace quell {
namespace {

MemberWorstCaseGain member_gain(const UncertainModel& plant, const StateSpace& K,
                                const WcgainOptions& options) {
  const StateSpace loop = robust_detail::negative_feedback_loop(plant.P, K);  // Δ = 0
  const Stability s = stability(loop);
  if (s != Stability::stable) {
    const Complex p = rightmost_pole(loop);
    return {.error = fmt::format("the loop at the centres of the ranges is {} (rightmost pole "
                                 "{:.6g}{:+.6g}j)",
                                 to_string(s), p.real(), p.imag()),
            .centre_unstable = true};
  }
  try {
    return {.gain = wcgain(plant, K, options)};
  } catch (const NumericalError& e) {
    return {.error = e.what()};
  }
}

// The rank of a member in the order of ArrayWorstCaseGain::worst: unstable centre, not
// computed, then by lower bound.
std::pair<int, double> badness(const MemberWorstCaseGain& m) {
  if (m.centre_unstable) return {2, 0.0};
  if (!m.gain) return {1, 0.0};
  return {0, m.gain->lower};
}

}  // namespace

ArrayWorstCaseGain wcgain(const UncertainModelArray& array, const StateSpace& K,
                          const WcgainOptions& options, int threads) {
  robust_detail::check_array_controller("wcgain", array, K);
  ArrayWorstCaseGain r;
  r.members = robust_detail::analyse_members<MemberWorstCaseGain>(
      "wcgain", array.members.size(), threads,
      [&](std::size_t i) { return member_gain(array.members[i], K, options); });
  for (std::size_t i = 0; i < r.members.size(); ++i)
    if (badness(r.members[i]) > badness(r.members[r.worst])) r.worst = i;
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (const MemberWorstCaseGain& m : r.members) {
    r.lower = std::max(r.lower, m.gain ? m.gain->lower : m.centre_unstable ? inf : 0.0);
    r.upper = std::max(r.upper, m.gain ? m.gain->upper : inf);
  }
  return r;
}

}  // namespace quell
