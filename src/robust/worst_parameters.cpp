// The worst parameter values of an uncertain loop: a local maximization of ‖Fu(P, Δ(δ))‖∞ over
// the box δ ∈ [−1, 1]ᵏ by cyclic coordinate search (Nocedal & Wright, "Numerical Optimization",
// 2nd ed., 2006, §9.3), each line search a uniform grid over [−1, 1] refined by golden section
// (Kiefer 1953) around its best point. Every value it returns is attained: the gain is the H∞
// norm of the loop at those values (quell::norm_hinf), a lower bound on the worst case.
#include <algorithm>
#include <cmath>
#include <limits>

#include "quell/analysis/norms.hpp"
#include "quell/linalg/golden_section.hpp"
#include "quell/robust/upper_lft.hpp"
#include "robust/worst_case_gain.hpp"

namespace quell::robust_detail {
namespace {

// Points of each line search's grid over [−1, 1] (the ends included: worst cases often sit at a
// range's end), and the golden section's bracket there.
constexpr int kLinePoints = 9;
constexpr double kLineTolerance = 1e-6;
// The sweeps stop when one gains less than this (relative), or after kMaxSweeps.
constexpr double kSweepGain = 1e-6;
constexpr int kMaxSweeps = 8;
// The H∞ norm's relative accuracy: far below the sweep's stop.
constexpr double kSearchNormTolerance = 1e-9;

class LoopGain {
 public:
  explicit LoopGain(const UncertainModel& loop) : loop_(loop) {}

  double operator()(const std::vector<double>& delta) const {
    const Eigen::Index R = loop_.perturbation_size();
    Matrix Delta = Matrix::Zero(R, R);
    Eigen::Index at = 0;
    for (std::size_t i = 0; i < delta.size(); ++i) {
      Delta.diagonal().segment(at, loop_.repetitions[i]).setConstant(delta[i]);
      at += loop_.repetitions[i];
    }
    return norm_hinf(upper_lft(loop_.P, Delta), kSearchNormTolerance).value;
  }

 private:
  const UncertainModel& loop_;
};

// The best δᵢ along coordinate i, the others fixed; `best` holds the gain at `delta`.
void line_search(const LoopGain& gain, std::vector<double>& delta, std::size_t i, double& best) {
  std::vector<double> trial = delta;
  const auto at = [&](double x) {
    trial[i] = std::clamp(x, -1.0, 1.0);
    return gain(trial);
  };
  double top = best, top_x = delta[i];
  int top_k = -1;
  for (int k = 0; k < kLinePoints; ++k) {
    const double x = -1.0 + 2.0 * k / (kLinePoints - 1), value = at(x);
    if (value > top) {
      top = value;
      top_x = x;
      top_k = k;
    }
    if (std::isinf(value)) break;
  }
  if (top_k >= 0 && !std::isinf(top)) {
    const double step = 2.0 / (kLinePoints - 1);
    const GoldenSectionMaximum refined = golden_section_maximum(
        at, std::max(-1.0, top_x - step), std::min(1.0, top_x + step), kLineTolerance);
    if (refined.value > top) {
      top = refined.value;
      top_x = refined.x;
    }
  }
  if (top > best) {
    best = top;
    delta[i] = top_x;
  }
}

}  // namespace

WorstParameters worst_parameters(const UncertainModel& loop,
                                 const std::vector<std::vector<double>>& starts) {
  const LoopGain gain(loop);
  WorstParameters worst{.gain = -1.0};
  for (std::vector<double> start : starts) {
    for (double& d : start) d = std::clamp(d, -1.0, 1.0);
    const double value = gain(start);
    if (value > worst.gain) worst = {.delta = std::move(start), .gain = value};
    if (std::isinf(worst.gain)) return worst;
  }
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    const double before = worst.gain;
    for (std::size_t i = 0; i < worst.delta.size() && !std::isinf(worst.gain); ++i)
      line_search(gain, worst.delta, i, worst.gain);
    if (std::isinf(worst.gain) || worst.gain - before <= kSweepGain * before) break;
  }
  return worst;
}

}  // namespace quell::robust_detail
