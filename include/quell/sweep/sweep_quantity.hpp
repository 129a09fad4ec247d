// A quantity of a sweep's records that a report draws (docs/sweep.md "Report"): one of the
// recorded scalars (kScalarColumns) or one derived from them per point, with its label and the
// direction in which it is worse, so that a figure can name its worst point.
//
//   const SweepQuantity q = sweep_quantity("rms_reduction_db", {});
//   q.value(record)  // 20·log10(rms_open / rms_closed) at the point, or none
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quell/sweep/point_record.hpp"

namespace quell::sweep {

// Which way a quantity is worse: a larger closed-loop RMS, γ, peak or pole margin (closer to
// instability) is worse; a smaller reduction or stable_on_full (0: unstable) is.
enum class Worse { higher, lower };

// The quantities derived from the recorded scalars:
//   rms_reduction_db = 20·log10(rms_open / rms_closed): the tip RMS reduction of the controller
//     under the disturbance (none when either is missing, zero or infinite);
//   effort_ratio = peak_effort / the effort limit (the motors' feasibility: > 1 is beyond the
//     limit; needs SweepQuantityOptions::effort_limit).
inline constexpr std::array<std::string_view, 2> kDerivedQuantities{"rms_reduction_db",
                                                                    "effort_ratio"};

struct SweepQuantityOptions {
  std::optional<double> effort_limit;  // the largest |u| the actuators give (N·m for a torque)
};

struct SweepQuantity {
  std::string name;   // a column of kScalarColumns or one of kDerivedQuantities
  std::string label;  // in words, with the unit: "tip RMS reduction [dB]"
  Worse worse = Worse::higher;
  std::optional<std::size_t> column;  // its index in kScalarColumns (none for a derived one)
  SweepQuantityOptions options;

  // The quantity at the point (none where the case does not compute it). A NaN is none. Where
  // the loop is unstable (stable_on_full = 0: its disturbance run is not simulated, the record's
  // rms_closed none) rms_closed is +inf and rms_reduction_db −inf, as the record's peaks are.
  std::optional<double> value(const PointRecord& record) const;
};

// The quantity called `name`. Throws InvalidArgument "NAME: not a recorded quantity (one of …)"
// naming the nearest, and for effort_ratio without a finite positive effort limit.
SweepQuantity sweep_quantity(std::string_view name, const SweepQuantityOptions& options);

// The quantities a report draws when none is asked for: rms_reduction_db, rms_closed,
// peak_effort, gamma, worst_pole_margin, and effort_ratio when there is an effort limit.
std::vector<std::string> default_report_quantities(const SweepQuantityOptions& options);

}  // namespace quell::sweep
