// The per-point record of a sweep: the figures of thesis chapter 4's comparison (FOL/FCL,
// sections 4.4–4.5), the modal frequencies (3.3), the Hankel singular values (3.6) and the
// sampled loop (chapter 5), read from a StudyResult.
#include "quell/sweep/point_record.hpp"

#include <algorithm>
#include <cmath>

namespace quell::sweep {
namespace {

// The position of a scalar column; a name not in kScalarColumns does not compile.
consteval std::size_t column(std::string_view name) {
  const auto* found = std::find(kScalarColumns.begin(), kScalarColumns.end(), name);
  if (found == kScalarColumns.end()) throw "not a scalar column";
  return std::size_t(found - kScalarColumns.begin());
}

std::optional<double> number(double value) {
  return std::isnan(value) ? std::nullopt : std::optional<double>(value);
}

std::vector<double> entries(const Vector& v) { return {v.data(), v.data() + v.size()}; }

void record_controller(const study::StudyController& c, PointRecord& r) {
  r.scalars[column("controller_states")] = double(c.K.nx());
  if (c.hinf) r.scalars[column("gamma")] = c.hinf->gamma;
  const LoopCase& fcl = c.loops.full_closed;
  r.scalars[column("stable_on_full")] = fcl.analysis.stable ? 1.0 : 0.0;
  r.scalars[column("worst_pole_margin")] = fcl.analysis.worst_pole_margin;
  r.scalars[column("fcl_hinf_db")] = fcl.analysis.hinf_db_total;
  if (c.reduction_db) r.scalars[column("reduction_db")] = *c.reduction_db;
  r.scalars[column("peak_ratio")] = number(c.peak_ratio);
  const Vector& peak = fcl.response.peak;
  const Eigen::Index outputs = Eigen::Index(c.signals.performance.size());
  if (peak.size() > 0) r.scalars[column("peak_closed")] = peak(0);
  if (peak.size() > outputs)
    r.scalars[column("peak_effort")] = peak.tail(peak.size() - outputs).maxCoeff();
}

// The robust stage's margin (0 when the centre of the ranges is unstable: no box is stable) and
// the stable fraction of its Monte-Carlo plants.
void record_robust(const study::StudyRobust& s, PointRecord& r) {
  r.scalars[column("robust_margin_lower")] = s.stability ? s.stability->margin.lower : 0.0;
  r.scalars[column("robust_margin_upper")] = s.stability ? s.stability->margin.upper : 0.0;
  const auto& stable = s.monte_carlo.stable;
  if (!stable.empty())
    r.scalars[column("monte_carlo_stable_fraction")] =
        double(std::count(stable.begin(), stable.end(), true)) / double(stable.size());
}

}  // namespace

PointRecord record_study(const study::StudyResult& result) {
  PointRecord r;
  r.scalars[column("modes")] = double(result.model.modes.modes());
  r.scalars[column("full_states")] = double(result.model.full.sys.nx());
  r.arrays[0] = entries(result.model.modes.frequencies_hz());
  if (result.reduction) {
    const ReductionResult& reduced = result.reduction->reduced;
    r.scalars[column("reduced_states")] = double(reduced.order);
    if (reduced.error_bound) r.scalars[column("reduction_error_bound")] = *reduced.error_bound;
    r.arrays[1] = entries(reduced.hsv);
  }
  if (result.controller) record_controller(*result.controller, r);
  if (result.vibration) {
    if (result.vibration->rms_open) r.scalars[column("rms_open")] = *result.vibration->rms_open;
    if (result.vibration->rms_closed)
      r.scalars[column("rms_closed")] = *result.vibration->rms_closed;
  }
  if (result.hardware) {
    const hardware::HardwareLoopResult& loop = result.hardware->loop;
    if (loop.peak.size() > 0) r.scalars[column("hardware_peak")] = loop.peak(0);
    if (loop.applied.size() > 0)
      r.scalars[column("hardware_peak_applied")] = loop.applied.cwiseAbs().maxCoeff();
    r.scalars[column("hardware_diverged")] = loop.diverged ? 1.0 : 0.0;
  }
  if (result.robust) record_robust(*result.robust, r);
  return r;
}

}  // namespace quell::sweep
