// The pieces of wcgain, private to the robust module: the skewed-μ upper bound on the worst-case
// gain at one frequency, and the search for the worst parameter values in the box.
#pragma once

#include <functional>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/robust/block_structure.hpp"
#include "quell/robust/mussv.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell::robust_detail {

// The structure diag(blocks, Δp) with Δp a full complex nd×ne block (e → d), and the loop's
// response N with its last ne rows (e) divided by β.
BlockStructure with_performance_block(const BlockStructure& blocks, Eigen::Index nd,
                                      Eigen::Index ne);
ComplexMatrix skewed(const ComplexMatrix& N, Eigen::Index ne, double beta);

// The least β, to the relative `tolerance`, with μ's upper bound of skewed(N, ne, β) ≤ 1 for
// with_performance_block(blocks, nd, ne): N is (Σc + ne)×(Σr + nd), the loop at one frequency
// from [w; d] to [z; e]. β is the bracket's upper end, where the bound ≤ 1 was computed, so it
// bounds max over the box of σ̄(Fu(N, Δ)) (the main loop theorem); inf when μ's upper bound of
// N11 is not below 1 (stability over the box not certified).
double skewed_mu_gain(const ComplexMatrix& N, const BlockStructure& blocks, Eigen::Index nd,
                      Eigen::Index ne, double tolerance);

struct WorstParameters {
  std::vector<double> delta;  // normalized, in [−1, 1], one per parameter
  double gain = 0.0;          // ‖Fu(loop.P, Δ(delta))‖∞ (inf: that loop is unstable)
};

// A local maximization of the H∞ norm of Fu(loop.P, Δ(δ)) over δ ∈ [−1, 1]ᵏ: the best of the
// starts (each clipped to the box), then sweeps of line searches along each δᵢ (a grid over
// [−1, 1] refined by golden section), until a sweep gains less than 1e-6 (relative). Stops at
// the first unstable loop (gain inf). `starts` is not empty, each of k entries.
WorstParameters worst_parameters(const UncertainModel& loop,
                                 const std::vector<std::vector<double>>& starts);

// The worst delays of `plant` at the other values fixed: a coordinate search over each delay
// channel's θ (the entries of `values` after the parameters) on a uniform grid over
// [0, max_delay] (the ends included) and at `candidates` (one per channel, e.g. the delays
// equivalent to a worst Δ; empty: none), keeping the θ of the largest `gain`, sweeps until one
// gains nothing (at most 3). Stops at the first infinite gain (an unstable loop).
std::vector<double> worst_delays(const UncertainModel& plant, std::vector<double> values,
                                 const std::function<double(const std::vector<double>&)>& gain,
                                 const std::vector<double>& candidates);

}  // namespace quell::robust_detail
