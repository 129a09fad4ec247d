// Grids of a sweep: the Cartesian product in row-major order, and Monte Carlo points from
// std::mt19937_64 (Matsumoto & Nishimura 1998; the 64-bit generator of Nishimura 2000, whose
// 10000th output the C++ standard fixes, [rand.predef]) mapped to [0, 1) with its top 53 bits.
#include "quell/sweep/sweep_grid.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <random>

#include "quell/base/error.hpp"

namespace quell::sweep {
namespace {

std::vector<std::string> checked_paths(const std::vector<SweepVariable>& variables) {
  require(!variables.empty(), "a sweep needs at least one --over PATH=LIST");
  std::vector<std::string> paths;
  for (const SweepVariable& v : variables) {
    require(std::find(paths.begin(), paths.end(), v.path) == paths.end(),
            "--over {}: {} is swept twice", v.text, v.path);
    paths.push_back(v.path);
  }
  return paths;
}

std::vector<std::string> texts(const std::vector<SweepVariable>& variables) {
  std::vector<std::string> result;
  for (const SweepVariable& v : variables) result.push_back(v.text);
  return result;
}

// A double in [0, 1) from the 53 high bits of one output (every such double equally likely).
double unit_uniform(std::mt19937_64& generator) {
  constexpr double kTwoToMinus53 = 0x1p-53;
  return double(generator() >> 11) * kTwoToMinus53;
}

}  // namespace

SweepGrid cartesian_grid(const std::vector<SweepVariable>& variables) {
  SweepGrid grid{.paths = checked_paths(variables),
                 .description = fmt::format("{}", fmt::join(texts(variables), " × "))};
  double count = 1.0;
  for (const SweepVariable& v : variables) count *= double(v.values.size());
  require(count <= double(kMaxSweepPoints), "the grid {} has {} points, more than the {} allowed",
          grid.description, count, kMaxSweepPoints);
  const Eigen::Index n = Eigen::Index(count);
  const Eigen::Index m = Eigen::Index(variables.size());
  grid.values.resize(n, m);
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index rest = k;
    for (Eigen::Index j = m - 1; j >= 0; --j) {
      const std::vector<double>& values = variables[std::size_t(j)].values;
      const Eigen::Index size = Eigen::Index(values.size());
      grid.values(k, j) = values[std::size_t(rest % size)];
      rest /= size;
    }
  }
  return grid;
}

SweepGrid monte_carlo_grid(const std::vector<SweepVariable>& variables, std::size_t samples,
                           std::uint64_t seed) {
  SweepGrid grid{.paths = checked_paths(variables),
                 .description = fmt::format("monte carlo {} points, seed {}: {}", samples, seed,
                                            fmt::join(texts(variables), ", "))};
  require(samples > 0 && samples <= kMaxSweepPoints, "--samples {}: expected 1 to {} random points",
          samples, kMaxSweepPoints);
  std::mt19937_64 generator(seed);
  grid.values.resize(Eigen::Index(samples), Eigen::Index(variables.size()));
  for (Eigen::Index k = 0; k < grid.values.rows(); ++k) {
    for (std::size_t j = 0; j < variables.size(); ++j) {
      const SweepVariable& v = variables[j];
      const double u = unit_uniform(generator);
      const double value =
          v.range
              ? v.low + u * (v.high - v.low)
              : v.values[std::min(v.values.size() - 1, std::size_t(u * double(v.values.size())))];
      grid.values(k, Eigen::Index(j)) = value;
    }
  }
  return grid;
}

}  // namespace quell::sweep
