// Clipping: runs of samples at a column's extreme value (a saturated sensor or ADC).
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/signal/sample_checks.hpp"

namespace quell {
namespace {

// The samples of column x equal to `level` in runs of at least min_run.
std::vector<Eigen::Index> runs_at(const Eigen::Ref<const Eigen::VectorXd>& x, double level,
                                  Eigen::Index min_run) {
  std::vector<Eigen::Index> samples;
  for (Eigen::Index start = 0; start < x.size();) {
    Eigen::Index end = start;
    while (end < x.size() && x(end) == level) ++end;
    if (end - start >= min_run)
      for (Eigen::Index k = start; k < end; ++k) samples.push_back(k);
    start = end > start ? end : start + 1;
  }
  return samples;
}

}  // namespace

std::vector<ClippedSamples> find_clipping(const Eigen::Ref<const Eigen::MatrixXd>& x,
                                          Eigen::Index min_run) {
  require(min_run >= 2, "find_clipping: the run length must be >= 2, got {}", min_run);
  require(x.allFinite(), "find_clipping: the samples must be finite");
  std::vector<ClippedSamples> clipped;
  for (Eigen::Index j = 0; j < x.cols() && x.rows() > 0; ++j) {
    const double high = x.col(j).maxCoeff(), low = x.col(j).minCoeff();
    if (high == low) continue;  // constant: no rails (a record's other checks say so)
    // Two levels and nothing between them: a binary input by design (a PRBS, a square wave, the
    // record of SLICOT's IB01BD example), not a signal held at its rails.
    if (((x.col(j).array() == high) || (x.col(j).array() == low)).all()) continue;
    for (const double level : {high, low})
      if (std::vector<Eigen::Index> samples = runs_at(x.col(j), level, min_run); !samples.empty())
        clipped.push_back({j, level, std::move(samples)});
  }
  return clipped;
}

}  // namespace quell
