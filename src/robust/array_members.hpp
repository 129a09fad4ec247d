// The members of an uncertain model array evaluated independently, private to the robust module:
// the array analyses (robstab_array.cpp, wcgain_array.cpp, monte_carlo_array.cpp) run one
// member's analysis per task on run_tasks's threads (quell/base/run_tasks.hpp), each thread
// taking the next member, so the results do not depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <limits>
#include <string_view>
#include <vector>

#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/base/run_tasks.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/uncertain_model_array.hpp"
#include "robust/negative_feedback_loop.hpp"

namespace quell::robust_detail {

// analyse(i) for each member i on min(threads, members) threads; its results in member order.
// Throws InvalidArgument for threads < 1, and what analyse throws (that of the lowest member).
template <class Result, class Analyse>
std::vector<Result> analyse_members(std::string_view what, std::size_t members, int threads,
                                    const Analyse& analyse) {
  require(threads >= 1, "{}: threads is {} (expected ≥ 1)", what, threads);
  std::vector<Result> results(members);
  std::vector<std::exception_ptr> errors(members);
  std::atomic<std::size_t> next{0};
  // Each member's exception kept: the one rethrown is the lowest member's, whatever the threads.
  const auto run = [&](std::size_t i) {
    try {
      results[i] = analyse(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  run_tasks(int(std::min(std::size_t(threads), members)), [&](int) {
    for (std::size_t i = next++; i < members; i = next++) run(i);
  });
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return results;
}

// Throws InvalidArgument (naming `what`) unless the array is valid (check) and K fits its
// members (K: the last outputs y → the last inputs u, at most as many as they have).
inline void check_array_controller(std::string_view what, const UncertainModelArray& array,
                                   const StateSpace& K) {
  check(array);
  const UncertainModel& plant = array.members[0];
  const Eigen::Index R = plant.perturbation_size();
  const Eigen::Index ny = plant.P.ny() - R, nu = plant.P.nu() - R;
  require(K.nu() <= ny && K.ny() <= nu,
          "{}: K has {} inputs and {} outputs, the array's members {} outputs and {} inputs "
          "(expected K: y -> u)",
          what, K.nu(), K.ny(), ny, nu);
}

}  // namespace quell::robust_detail
