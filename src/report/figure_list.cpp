// The figures of a study's report, one list for results.json and report.html (docs/results-json.md
// "figures"), with the captions that cite the thesis figures they reproduce.
#include "quell/report/figure_list.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace quell::report {

std::vector<Figure> figure_list(const study::StudyResult& r) {
  std::vector<Figure> figures{
      {"mode_shapes.svg",
       fmt::format("the first {} mode shapes at the master DOFs (rows of the modal matrix)",
                   std::min(kModeShapes, r.model.modes.modes())),
       "model"}};
  if (const auto& id = r.identification) {
    if (!id->diagram.orders.empty())
      figures.push_back(
          {"stabilization.svg",
           fmt::format("stabilization diagram over model orders {}..{} ({} block rows): "
                       "the poles of each order and the selected modes (dashed)",
                       r.spec.identify->min_order, r.spec.identify->max_order,
                       id->diagram.block_rows),
           "identify"});
    figures.push_back(
        {"identify_frf.svg",
         fmt::format("frequency responses of the {} input → output pairs, one panel each (a row "
                     "per input): measured ({}), the identified model (order {}) and the case "
                     "model",
                     id->frf.size(),
                     r.spec.identify->method == study::IdentifySpec::Method::vf    ? "the table"
                     : r.spec.identify->method == study::IdentifySpec::Method::era ? "DFT"
                                                                                   : "H1",
                     id->identified.order),
         "identify"});
  }
  if (r.reduction && r.reduction->gramians) {
    figures.push_back(
        {"hsv.svg", "Hankel singular values of the oscillatory part (kept in blue)", "reduction"});
    figures.push_back({"gramians.svg",
                       fmt::format("Gramian diagonals of the {} oscillatory states: unbalanced "
                                   "(modal) and balanced (thesis Figs. 3.9-3.16)",
                                   r.reduction->reduced.split.oscillatory.nx()),
                       "reduction"});
  }
  if (r.comparison)
    figures.push_back({"tip.svg",
                       fmt::format("{} under the excitation: the models against the reference "
                                   "(thesis Figs. 3.8, 3.11, 3.14)",
                                   r.comparison->output),
                       "comparison"});
  if (const auto& k = r.controller) {
    figures.push_back({"loops.svg",
                       fmt::format("{} under the disturbance: full/reduced, open/closed loop "
                                   "(FOL/FCL/ROL/RCL)",
                                   k->output),
                       "controller"});
    if (k->loops.full_closed.analysis.disturbance_loop.ny() > 1)
      figures.push_back(
          {"efforts.svg", "control efforts of the closed loops (FCL, RCL)", "controller"});
    figures.push_back({"loops_sigma.svg",
                       "disturbance-to-output gain (singular value), open vs closed loop",
                       "controller"});
  }
  if (const auto& v = r.vibration) {
    figures.push_back(
        {"harmonic.svg",
         fmt::format("harmonic {}, {} → {}, open vs closed loop", v->quantity, v->input, v->output),
         "vibration"});
    if (v->random)
      figures.push_back({"random.svg",
                         fmt::format("random {} estimated from the disturbance run (H1, Welch), "
                                     "up to {:.4g} Hz",
                                     v->quantity, *v->band_hz),
                         "vibration"});
    if (v->psd)
      figures.push_back({"psd.svg",
                         fmt::format("PSD of {} (Welch), open vs closed loop", v->output),
                         "vibration"});
  }
  if (const auto& h = r.hardware) {
    figures.push_back(
        {"hardware_effort.svg",
         fmt::format("controller effort against the actuator envelope: requested, "
                     "applied and the limit at each sample (sampled loop with the "
                     "hardware){}",
                     h->largest_limit > 0.0 ? "; y axis clipped at 3x the largest limit" : ""),
         "hardware"});
    figures.push_back({"hardware_output.svg",
                       fmt::format("{}: the ideal continuous loop and the sampled loop with the "
                                   "actuators, sensor and delay",
                                   r.controller->output),
                       "hardware"});
  }
  if (r.robust && r.robust->stability)
    figures.push_back({"mu.svg",
                       "structured singular value of the loop over frequency: upper and lower "
                       "bounds (robust stability margin = 1 / peak)",
                       "robust"});
  if (r.robust && r.robust->worst_case)
    figures.push_back(
        {"worst_case.svg",
         fmt::format("{} → {} of the closed loop: nominal parameters, the worst parameters "
                     "found (wcgain's lower bound) and wcgain's upper bound over the ranges",
                     r.controller->input, r.controller->output),
         "robust"});
  if (r.robust && r.robust->performance_rms_histogram.counts.size() > 0) {
    const study::StudyRobust& s = *r.robust;
    figures.push_back(
        {"rms_histogram.svg",
         fmt::format("RMS of {} under the disturbance over the {} stable Monte-Carlo plants "
                     "({} of {} unstable, left out)",
                     r.controller->output, s.monte_carlo.stable_count,
                     s.monte_carlo.stable.size() - std::size_t(s.monte_carlo.stable_count),
                     s.monte_carlo.stable.size()),
         "robust"});
  }
  if (!r.robust_poses.empty())
    figures.push_back({"robust_poses.svg",
                       fmt::format("robust stability margin of the controller at each of the {} "
                                   "poses (the table's order): lower and upper bounds",
                                   r.robust_poses.size()),
                       "robust"});
  return figures;
}

}  // namespace quell::report
