// Robust stability margins from μ over frequency (Packard & Doyle, Automatica 29, 1993, §10;
// Zhou, Doyle & Glover, "Robust and Optimal Control", 1996, Theorem 11.8: M–Δ is stable for all
// stable Δ with ‖Δ‖∞ < 1/β iff sup_ω μ(M(jω)) ≤ β), and their check by the poles of the loop
// closed with the destabilizing perturbation found by the lower bound.
#include "quell/robust/robstab.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "robust/destabilizing_values.hpp"
#include "robust/negative_feedback_loop.hpp"

namespace quell {
namespace {

constexpr Eigen::Index kDefaultPoints = 200;

}  // namespace

RobustStabilityMargin robstab(const StateSpace& M, const BlockStructure& blocks,
                              const RobstabOptions& options) {
  check_block_structure(blocks, M.ny(), M.nu(), "robstab: M");
  require(stability(M) == Stability::stable,
          "robstab: the nominal loop M is {} (expected stable: Δ = 0 must be stable)",
          to_string(stability(M)));
  Vector w = options.frequencies;
  if (w.size() == 0) {
    const Vector grid = default_frequencies(M, kDefaultPoints);
    w.resize(grid.size() + 1);
    w << 0.0, grid;  // ω = 0: a real pole crossing through the origin
  }
  RobustStabilityMargin margin;
  margin.mu = mussv_frequency(M, blocks, w, options.mussv);
  const double inf = std::numeric_limits<double>::infinity();
  margin.lower = margin.mu.peak_upper > 0.0 ? 1.0 / margin.mu.peak_upper : inf;
  margin.upper = margin.mu.peak_lower > 0.0 ? 1.0 / margin.mu.peak_lower : inf;
  if (margin.mu.peak_lower > 0.0) {
    margin.critical_frequency = margin.mu.peak_lower_frequency;
    margin.Delta = margin.mu.worst.Delta.real();
  }
  return margin;
}

PhysicalRobustStability robstab(const UncertainModel& plant, const StateSpace& K,
                                const RobstabOptions& options) {
  const Eigen::Index R = plant.perturbation_size();
  const Eigen::Index ny = plant.P.ny() - R, nu = plant.P.nu() - R;
  require(K.nu() >= 1 && K.ny() >= 1 && K.nu() <= ny && K.ny() <= nu,
          "robstab: K has {} inputs and {} outputs, the plant {} outputs and {} inputs (expected "
          "K: y -> u, at most as many and at least one of each)",
          K.nu(), K.ny(), ny, nu);
  // Δ's channels of the loop: the plant's inputs and outputs that K leaves (a channel d → e)
  // play no part in its stability.
  std::vector<Eigen::Index> delta(static_cast<std::size_t>(R));
  std::iota(delta.begin(), delta.end(), Eigen::Index(0));
  const StateSpace M = subsystem(robust_detail::negative_feedback_loop(plant.P, K), delta, delta);
  PhysicalRobustStability result{.margin = robstab(M, plant.blocks(), options)};
  if (result.margin.Delta.size() == 0) return result;
  robust_detail::DestabilizingValues found = robust_detail::destabilizing_values(
      plant, result.margin.mu.worst.Delta, result.margin.critical_frequency);
  result.destabilizing = std::move(found.values);
  result.delay_Delta = std::move(found.delay_Delta);
  result.poles =
      poles(robust_detail::negative_feedback_loop(evaluate(plant, result.destabilizing), K));
  const Complex critical(0.0, result.margin.critical_frequency);
  Eigen::Index nearest = 0;
  (result.poles.array() - critical).abs().minCoeff(&nearest);
  result.critical_pole = result.poles(nearest);
  const double scale = std::max(result.margin.critical_frequency, poles(M).cwiseAbs().minCoeff());
  result.axis_distance = std::abs(result.critical_pole - critical) / scale;
  return result;
}

}  // namespace quell
