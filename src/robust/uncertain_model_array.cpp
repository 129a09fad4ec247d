// The checks of an uncertain model array (MATLAB's uss arrays: every member one family of Δ, the
// same uncertain blocks and ranges; Robust Control Toolbox, "Array of Uncertain Models").
#include "quell/robust/uncertain_model_array.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "quell/base/error.hpp"

namespace quell {
namespace {

// What differs between the uncertainty of member i and that of member 0 (empty: nothing).
std::string uncertainty_difference(const UncertainModel& a, const UncertainModel& b) {
  if (value_names(a) != value_names(b))
    return fmt::format("its values are [{}], member 0's [{}]", fmt::join(value_names(b), ", "),
                       fmt::join(value_names(a), ", "));
  if (to_string(a.blocks()) != to_string(b.blocks()))
    return fmt::format("its blocks are {}, member 0's {}", to_string(b.blocks()),
                       to_string(a.blocks()));
  for (std::size_t k = 0; k < a.parameters.size(); ++k) {
    const UncertainParameter &p = a.parameters[k], &q = b.parameters[k];
    if (p.nominal != q.nominal || p.lower != q.lower || p.upper != q.upper)
      return fmt::format("its '{}' is {} in [{}, {}], member 0's {} in [{}, {}]", q.name, q.nominal,
                         q.lower, q.upper, p.nominal, p.lower, p.upper);
  }
  for (std::size_t k = 0; k < a.delays.size(); ++k) {
    const LoopDelay &d = a.delays[k], &e = b.delays[k];
    if (d.max_delay != e.max_delay || d.inputs != e.inputs)
      return fmt::format(
          "its delay '{}' is up to {} s at inputs [{}], member 0's up to {} s at [{}]", e.name,
          e.max_delay, fmt::join(e.inputs, ", "), d.max_delay, fmt::join(d.inputs, ", "));
  }
  return {};
}

}  // namespace

void check(const UncertainModelArray& array) {
  require(!array.members.empty(), "model array: no members (expected at least one)");
  require(array.values.size() == array.members.size(),
          "model array: {} rows of values for {} members (expected one per member)",
          array.values.size(), array.members.size());
  const UncertainModel& first = array.members[0];
  for (std::size_t i = 0; i < array.members.size(); ++i) {
    require(array.values[i].size() == array.variables.size(),
            "model array: member {} has {} values for {} variables [{}]", i, array.values[i].size(),
            array.variables.size(), fmt::join(array.variables, ", "));
    const StateSpace& P = array.members[i].P;
    require(P.nu() == first.P.nu() && P.ny() == first.P.ny(),
            "model array: member {} has {} inputs and {} outputs, member 0 {} and {} (expected "
            "the same)",
            i, P.nu(), P.ny(), first.P.nu(), first.P.ny());
    const std::string difference = uncertainty_difference(first, array.members[i]);
    require(difference.empty(),
            "model array: member {} has another uncertainty than member 0: {} (expected one "
            "family of Δ)",
            i, difference);
  }
}

UncertainModelArray plant_array(const std::vector<StateSpace>& plants) {
  UncertainModelArray array;
  for (const StateSpace& G : plants) {
    array.members.push_back({.P = G});
    array.values.emplace_back();
  }
  check(array);
  return array;
}

}  // namespace quell
