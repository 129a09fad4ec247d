// The timing rule of the side-by-side comparison drivers (compare_*.cpp): the median wall time of
// repeated runs, robust to the noise of a shared machine.
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace quell::bench {

// Median wall time of `repeats` runs of `work`, in seconds.
inline double median_seconds(int repeats, const std::function<void()>& work) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    work();
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace quell::bench
