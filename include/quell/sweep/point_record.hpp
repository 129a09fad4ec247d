// What a sweep records at each point (docs/sweep.md): the scalars and arrays of a study's
// StudyResult that compare across a design space, one column each in the result store and the
// CSV export. A quantity the case does not compute (no reduction, no controller, no hardware) is
// empty (SQL NULL, an empty CSV field).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quell/study/study_result.hpp"

namespace quell::sweep {

// The scalar columns, in store and export order:
//   modes, full_states: the model; reduced_states, reduction_error_bound (2·Σ discarded σ): the
//   reduction; controller_states, gamma (H∞ only); stable_on_full (1/0: the controller on the
//   full plant, FCL), worst_pole_margin (FCL's max Re λ), fcl_hinf_db (FCL's whole map),
//   reduction_db (FOL − FCL of the output), peak_ratio (FCL/FOL peak of the output under the
//   disturbance), peak_closed (FCL's peak output), peak_effort (FCL's largest |u| over the
//   controls: the peak torque of a moment input); rms_open, rms_closed (the output over the
//   disturbance run); hardware_peak (the sampled loop's peak output), hardware_peak_applied
//   (its largest |u| applied), hardware_diverged (1/0); with an `uncertainty:` block
//   robust_margin_lower, robust_margin_upper (robstab's margin over the case's uncertain
//   parameters: 0 when the loop at the ranges' centre is unstable; upper inf when no
//   destabilizing perturbation was found) and monte_carlo_stable_fraction.
// A value that is not a number (a ratio of zero peaks) is empty; ±inf (an unstable loop's peak
// or norm) is kept.
inline constexpr std::array<std::string_view, 21> kScalarColumns{"modes",
                                                                 "full_states",
                                                                 "reduced_states",
                                                                 "reduction_error_bound",
                                                                 "controller_states",
                                                                 "gamma",
                                                                 "stable_on_full",
                                                                 "worst_pole_margin",
                                                                 "fcl_hinf_db",
                                                                 "reduction_db",
                                                                 "peak_ratio",
                                                                 "peak_closed",
                                                                 "peak_effort",
                                                                 "rms_open",
                                                                 "rms_closed",
                                                                 "hardware_peak",
                                                                 "hardware_peak_applied",
                                                                 "hardware_diverged",
                                                                 "robust_margin_lower",
                                                                 "robust_margin_upper",
                                                                 "monte_carlo_stable_fraction"};

// The array columns: frequencies_hz (every mode of the model, ascending) and hsv (the Hankel
// singular values of the oscillatory part, balanced reductions); with pose variables
// (pose_tracking.hpp) tracked_frequencies_hz (the model's modes in the ascending order of the
// grid's first point, each tracked there by MAC), tracked_order (each one's 1-based number in
// ascending order at the point) and tracked_mac (each one's smallest MAC along its path); their
// kinds are text (PointRecord::tracked_kinds).
inline constexpr std::array<std::string_view, 5> kArrayColumns{
    "frequencies_hz", "hsv", "tracked_frequencies_hz", "tracked_order", "tracked_mac"};

struct PointRecord {
  std::int64_t point = 0;     // row of the grid
  std::vector<double> swept;  // the grid's values at the point, one per variable
  std::array<std::optional<double>, kScalarColumns.size()> scalars;
  std::array<std::vector<double>, kArrayColumns.size()> arrays;
  // with pose variables: each tracked mode's kind at the point (the column tracked_kinds:
  // PointModeTracking::kinds, `vertical`, `lateral`, `ball_screw`, …), in the order of
  // tracked_frequencies_hz; empty otherwise
  std::vector<std::string> tracked_kinds;
  std::string error;     // the study's failure at this point ("" when it ran)
  double seconds = 0.0;  // wall time of the point's study (not exported: not reproducible)
};

// The scalars and arrays of `result` (point, swept, error and seconds left as they are).
PointRecord record_study(const study::StudyResult& result);

}  // namespace quell::sweep
