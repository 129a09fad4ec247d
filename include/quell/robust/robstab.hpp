// Robust stability margin (MATLAB robstab): the largest factor k such that the loop M–Δ is
// stable for every Δ in the structure with ‖Δ‖ < k, k = 1 / sup_ω μ(M(jω)) (Packard & Doyle,
// Automatica 29, 1993, §10; Zhou, Doyle & Glover 1996, Theorem 11.8), bounded by the μ bounds
// over frequency; for an uncertain plant and a controller, the destabilizing parameter values in
// physical units, checked by the poles of the loop built with them.
#pragma once

#include <optional>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/block_structure.hpp"
#include "quell/robust/mu_interval_bound.hpp"
#include "quell/robust/mussv_frequency.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell {

struct RobstabOptions {
  MussvFrequencyOptions mussv;
  // The frequencies (rad/s, ascending); empty: ω = 0 and the default grid of M (200 points).
  Vector frequencies;
  // Also the margin certified over every frequency (mu_interval_bound, started from the grid's
  // peak; its `start` is ignored). Opt-in: 0.2 s on the 5-DOF arm's 73-state loop of one real
  // parameter, but 4–23 s on the robust-performance loops of the musyn tests (a 4×3 full block).
  // For an uncertain model whose nominals are off their ranges' centres, the level search again
  // with each box certified (one certificate per level tried: 1.07 s on that 5-DOF loop; 38.9 s
  // for the two such runs of the 2L2JM case file's CLI test).
  bool certify = false;
  MuIntervalOptions interval;
};

// The lower margin certified over every ω ∈ [0, ∞), not only on the grid.
struct CertifiedMargin {
  // 1 / the certified bound: stable for every ‖Δ‖ < lower at every frequency; 0 if the cover
  // stopped short of ∞ (max_evaluations) and nothing is claimed.
  double lower = 0.0;
  int intervals = 0;
  // rad/s: the cover reached [0, frequency_covered] (inf: the whole axis).
  double frequency_covered = 0.0;
  // rad/s: the interval where the certificate failed hardest (worst_to inf: the tail ω ≥
  // worst_from); both 0 if the grid's peak was certified everywhere.
  double worst_from = 0.0, worst_to = 0.0;
};

struct RobustStabilityMargin {
  // 1 / peak μ upper bound on the grid: stable for every ‖Δ‖ < lower at the grid's frequencies
  // (between them μ may be larger: see `certified`); at most `upper` (where the certificate's
  // search found a destabilizing Δ below the grid's bound, lower is capped at its norm).
  double lower = 0.0;
  double upper = 0.0;  // 1 / peak μ lower bound: a Δ of norm `upper` destabilizes (inf: none found)
  double critical_frequency = 0.0;  // rad/s where that Δ puts a pole of the loop
  Matrix Delta;  // that Δ (normalized, real on real blocks), empty if none was found
  MussvFrequencyResult mu;
  std::optional<CertifiedMargin> certified;  // when RobstabOptions::certify
};

// The margin of the stable loop M–Δ (M(s) from Δ's outputs to its inputs, Σc outputs and Σr
// inputs for the structure). The upper margin is the better of the power iteration on the grid
// and, when certified, at the interval where the certificate failed hardest (for one real
// scalar δ: the exact crossing near it, M(jω) real, δ = 1/M(jω)). Throws InvalidArgument if M
// does not fit the structure or is unstable (Δ = 0 is then already unstable); as
// mussv_frequency and mu_interval_bound otherwise.
RobustStabilityMargin robstab(const StateSpace& M, const BlockStructure& blocks,
                              const RobstabOptions& options = {});

struct PhysicalRobustStability {
  RobustStabilityMargin margin;  // for δ normalized to [−1, 1] over each parameter's range
  // The values of the destabilizing Δ (empty if none), as value_names lists them: the
  // parameters, then per delay channel the delay equivalent to its complex Δ at the critical
  // frequency (equivalent_delay).
  std::vector<double> destabilizing;
  ComplexVector delay_Delta;  // per delay channel, its Δ (normalized: |Δ| ≤ margin.upper)
  // Of the closed loop with the plant at those values, its delays as Padé approximants of order
  // kDelayPadeOrder (quell::evaluate).
  ComplexVector poles;
  // The pole nearest j·critical_frequency and its distance relative to max(ω, the smallest
  // nominal closed-loop pole magnitude): ≤ 0.01 is "on the axis within 1 %". (For skewed ranges
  // whose only destabilizing Δ found is an unstable box centre: its rightmost pole, and
  // critical_frequency its |imaginary part|.)
  Complex critical_pole;
  double axis_distance = 0.0;
};

// The margin of the plant's family under the controller K (y → u, negative feedback u = −K y),
// with the worst parameter values in physical units and the verification by poles. K maps the
// last K.nu() outputs to the last K.ny() inputs (as monte_carlo and wcgain): a controller that
// uses a subset of the measurements and commands, the same as K padded with zeros to every
// input and output; the signals it leaves (a channel d → e) play no part. The ranges grow about
// the nominals (MATLAB robstab: "the factor by which the uncertainty ranges can grow"): a margin
// k means stability for every pᵢ in [nᵢ − k(nᵢ − lᵢ), nᵢ + k(uᵢ − nᵢ)], and `destabilizing` lies
// in the box of level margin.upper. With every nominal at its range's centre that is cᵢ ± k·hᵢ,
// one μ sweep of the loop; otherwise a bisection on k of sweeps of the loop re-centred at the
// box's centre (robstab.cpp), margin.mu the sweep at level margin.lower (its peak ≈ 1/lower),
// margin.Delta the destabilizing Δ of the LFT (δ about the centres). A delay's block scales its
// cover: k·W(s) with W = delay_cover(τ) (as MATLAB scales an ultidyn's bound); for k ≥ 1,
// k·|W_τ(jω)| ≥ |W_kτ(jω)| at every ω, so the margin certifies every delay up to k·τ (together
// with the ranges' boxes); for k < 1 it certifies less than k·τ, and no delay at all when
// k < 1/kDelayCoverGain (|e^{−jωθ} − 1| reaches 2 at high ω, k·|W| does not): rerun with a
// smaller τ. A plant without Δ (no parameter and no delay: UncertainModel{.P = G}) has the
// margin of its loop's stability alone: lower = upper = inf, nothing destabilizing. Throws
// InvalidArgument if K has no input or output, more than the plant, or the loop at the nominal
// values is unstable.
PhysicalRobustStability robstab(const UncertainModel& plant, const StateSpace& K,
                                const RobstabOptions& options = {});

}  // namespace quell
