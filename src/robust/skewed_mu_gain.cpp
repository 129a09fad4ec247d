// The worst-case gain at one frequency bounded by skewed μ (Zhou, Doyle & Glover, "Robust and
// Optimal Control", 1996, Theorem 11.9, the main loop theorem; Packard & Doyle, Automatica 29,
// 1993, §10): with a fictitious full complex block Δp closing e → d, μ(diag(I, I/β)·N) < 1 for
// diag(Δ, Δp) iff μ_Δ(N11) < 1 and σ̄(Fu(N, Δ)) < β for every Δ in the unit box; μ's upper bound
// is non-increasing in β (the scaled rows only shrink Nᴴ D N), so β is found by a bracketing root
// search.
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "robust/mu_bounds.hpp"
#include "robust/worst_case_gain.hpp"

namespace quell::robust_detail {
namespace {

// The bracket's upper end doubles at most this often from its start (a factor 2^200 ≈ 1e60).
constexpr int kMaxDoublings = 200;
constexpr int kMaxSteps = 100;

double largest_singular_value(const ComplexMatrix& A) {
  return Eigen::JacobiSVD<ComplexMatrix>(A).singularValues()(0);
}

}  // namespace

BlockStructure with_performance_block(const BlockStructure& blocks, Eigen::Index nd,
                                      Eigen::Index ne) {
  BlockStructure augmented = blocks;
  augmented.push_back({.kind = BlockKind::full_complex,
                       .rows = static_cast<int>(nd),
                       .cols = static_cast<int>(ne)});
  return augmented;
}

ComplexMatrix skewed(const ComplexMatrix& N, Eigen::Index ne, double beta) {
  ComplexMatrix M = N;
  M.bottomRows(ne) /= beta;
  return M;
}

double skewed_mu_gain(const ComplexMatrix& N, const BlockStructure& blocks, Eigen::Index nd,
                      Eigen::Index ne, double tolerance) {
  const Eigen::Index R = perturbation_cols(blocks), C = perturbation_rows(blocks);
  const double inf = std::numeric_limits<double>::infinity();
  // β → ∞ leaves μ_Δ(N11): not below 1, no β certifies the gain.
  if (mu_upper_bound(N.topLeftCorner(R, C), blocks) >= 1.0) return inf;
  const BlockStructure augmented = with_performance_block(blocks, nd, ne);
  // g(β) = log of the bound at β, decreasing; the gain is where it crosses 0.
  const auto g = [&](double beta) {
    return std::log(mu_upper_bound(skewed(N, ne, beta), augmented));
  };
  // μ(diag(I, I/β)N) ≥ σ̄(N22)/β: at β = σ̄(N22) the bound is at least 1.
  const double nominal = largest_singular_value(N.bottomRightCorner(ne, nd));
  const double start = std::max(nominal, largest_singular_value(N));
  if (start == 0.0) return 0.0;
  double lo = nominal, hi = 2.0 * start, g_hi = g(hi);
  for (int k = 0; g_hi > 0.0; ++k) {
    if (k == kMaxDoublings) return inf;
    lo = hi;
    hi *= 2.0;
    g_hi = g(hi);
  }
  if (lo == 0.0) lo = hi * tolerance;  // N22 = 0: the gain may be anywhere below hi
  double g_lo = g(lo);
  if (g_lo <= 0.0) return lo;
  // The Illinois variant of regula falsi on g over log β (Dowell & Jarratt, BIT 11, 1971): the
  // bracket [lo, hi] keeps g(lo) > 0 ≥ g(hi) and shrinks superlinearly.
  // The bracket is certified at every step, so a search cut short by kMaxSteps is still a bound.
  int side = 0;  // the end replaced last time: −1 lo, +1 hi
  for (int step = 0; step < kMaxSteps && hi - lo > tolerance * hi; ++step) {
    const double a = std::log(lo), b = std::log(hi);
    double x = (a * g_hi - b * g_lo) / (g_hi - g_lo);
    // Keep the trial strictly inside, away from the ends by a tenth of the tolerance.
    const double margin = 0.1 * tolerance;
    x = std::clamp(x, a + margin, b - margin);
    const double mid = std::exp(x), g_mid = g(mid);
    if (g_mid <= 0.0) {
      hi = mid;
      g_hi = g_mid;
      if (side == +1) g_lo *= 0.5;
      side = +1;
    } else {
      lo = mid;
      g_lo = g_mid;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    }
  }
  return hi;
}

}  // namespace quell::robust_detail
