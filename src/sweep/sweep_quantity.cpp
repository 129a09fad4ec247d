// The quantities of a sweep's report: the recorded scalars with their labels and worse
// directions, and those derived from them (docs/sweep.md "Report").
#include "quell/sweep/sweep_quantity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "quell/base/error.hpp"
#include "quell/yaml/nearest_name.hpp"

namespace quell::sweep {
namespace {

struct Meaning {
  std::string_view label;
  Worse worse;
};

// The label and worse direction of each column of kScalarColumns, in its order.
constexpr std::array<Meaning, kScalarColumns.size()> kScalarMeanings{{
    {"modes of the model", Worse::higher},
    {"states of the full model", Worse::higher},
    {"states of the reduced model", Worse::higher},
    {"reduction error bound 2·Σσ", Worse::higher},
    {"controller states", Worse::higher},
    {"γ (H∞)", Worse::higher},
    {"stable on the full plant (1/0)", Worse::lower},
    {"worst closed-loop pole: max Re λ [1/s]", Worse::higher},
    {"closed-loop H∞ norm [dB]", Worse::higher},
    {"frequency-response reduction FOL − FCL [dB]", Worse::lower},
    {"peak ratio FCL/FOL under the disturbance", Worse::higher},
    {"closed-loop peak output", Worse::higher},
    {"peak control effort (torque)", Worse::higher},
    {"open-loop RMS output", Worse::higher},
    {"closed-loop RMS output (tip RMS)", Worse::higher},
    {"sampled loop's peak output", Worse::higher},
    {"sampled loop's peak applied effort", Worse::higher},
    {"sampled loop diverged (1/0)", Worse::higher},
    {"robust stability margin (lower bound)", Worse::lower},
    {"robust stability margin (upper bound)", Worse::lower},
    {"Monte-Carlo stable fraction", Worse::lower},
}};

std::optional<double> finite_or_inf(std::optional<double> v) {
  if (v && std::isnan(*v)) return std::nullopt;
  return v;
}

std::optional<double> scalar(const PointRecord& r, std::string_view name) {
  const auto at = std::find(kScalarColumns.begin(), kScalarColumns.end(), name);
  return finite_or_inf(r.scalars[std::size_t(at - kScalarColumns.begin())]);
}

// Whether the controller does not stabilize the full plant at the point (stable_on_full = 0):
// its disturbance run is not simulated, so the closed-loop RMS is recorded as none.
bool unstable(const PointRecord& r) {
  const std::optional<double> stable = scalar(r, "stable_on_full");
  return stable && *stable == 0.0;
}

std::vector<std::string> quantity_names() {
  std::vector<std::string> names(kScalarColumns.begin(), kScalarColumns.end());
  names.insert(names.end(), kDerivedQuantities.begin(), kDerivedQuantities.end());
  return names;
}

}  // namespace

std::optional<double> SweepQuantity::value(const PointRecord& record) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if ((name == "rms_closed" || name == "rms_reduction_db") && unstable(record))
    return name == "rms_closed" ? kInf : -kInf;
  if (column) return finite_or_inf(record.scalars[*column]);
  if (name == "rms_reduction_db") {
    const auto open = scalar(record, "rms_open"), closed = scalar(record, "rms_closed");
    if (!open || !closed || !std::isfinite(*open) || !std::isfinite(*closed) || *open <= 0.0 ||
        *closed <= 0.0)
      return std::nullopt;
    return 20.0 * std::log10(*open / *closed);
  }
  const auto effort = scalar(record, "peak_effort");
  if (!effort) return std::nullopt;
  return *effort / *options.effort_limit;
}

SweepQuantity sweep_quantity(std::string_view name, const SweepQuantityOptions& options) {
  const auto at = std::find(kScalarColumns.begin(), kScalarColumns.end(), name);
  if (at != kScalarColumns.end()) {
    const std::size_t c = std::size_t(at - kScalarColumns.begin());
    return {.name = std::string(name),
            .label = std::string(kScalarMeanings[c].label),
            .worse = kScalarMeanings[c].worse,
            .column = c,
            .options = options};
  }
  if (name == "rms_reduction_db")
    return {.name = std::string(name),
            .label = "tip RMS reduction 20·log10(rms_open/rms_closed) [dB]",
            .worse = Worse::lower,
            .options = options};
  require(name == "effort_ratio", "{}: not a recorded quantity{}", name,
          suggestion(name, quantity_names()));
  require(
      options.effort_limit && std::isfinite(*options.effort_limit) && *options.effort_limit > 0.0,
      "effort_ratio: needs the effort limit of the motors (a finite number > 0)");
  return {.name = "effort_ratio",
          .label = fmt::format("peak effort / the limit {:g} (> 1: beyond the motors)",
                               *options.effort_limit),
          .worse = Worse::higher,
          .options = options};
}

std::vector<std::string> default_report_quantities(const SweepQuantityOptions& options) {
  std::vector<std::string> names{"rms_reduction_db", "rms_closed", "peak_effort", "gamma",
                                 "worst_pole_margin"};
  if (options.effort_limit) names.emplace_back("effort_ratio");
  return names;
}

}  // namespace quell::sweep
