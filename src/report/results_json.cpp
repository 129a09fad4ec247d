// results.json of a study (docs/results-json.md): each stage's key numbers as JSON, the figures
// listed by quell::report::figure_list.
#include "quell/report/results_json.hpp"

#include "quell/io/json_value.hpp"
#include "quell/report/figure_list.hpp"
#include "quell/report/hardware_loop_json.hpp"
#include "quell/report/identification_json.hpp"

namespace quell::report {
namespace {

using nlohmann::json;
using study::StudyResult;

json model_json(const StudyResult& r) {
  const StateSpace& full = r.model.full.sys;
  return {{"source", r.spec.model.source},
          {"modes", r.model.modes.modes()},
          {"states", full.nx()},
          {"rigid_modes", r.model.full.rigid_modes},
          {"frequencies_hz", json_vector(r.model.modes.frequencies_hz())},
          {"inputs", full.input_names()},
          {"outputs", full.output_names()}};
}

json reduction_json(const study::StudyReduction& s) {
  const ReductionResult& red = s.reduced;
  json result{{"order", red.order},
              {"rigid_states", red.split.rigid.nx()},
              {"hsv", json_vector(red.hsv)},
              {"warnings", red.warnings},
              {"error_bound", json_number(red.error_bound)},
              {"hinf_error", json_number(red.hinf_error)},
              {"dc_gain_error", json_number(red.dc_gain_error)}};
  if (s.truncated) result["truncated_order"] = s.truncated->order;
  return result;
}

json comparison_json(const study::StudyComparison& c) {
  json result{{"output", c.output}};
  if (!c.errors) return result;
  json table = json::array();
  for (std::size_t k = 0; k < c.models.size(); ++k)
    table.push_back({{"model", c.models[k]},
                     {"rms", json_number(c.errors->rms(Eigen::Index(k)))},
                     {"normalized_rms", json_number(c.errors->normalized_rms(Eigen::Index(k)))}});
  result["normalized_rms"] = table;
  return result;
}

json loop_json(const LoopCase& c) {
  json hinf = json::array();
  for (const double v : c.analysis.hinf_db) hinf.push_back(json_number(v));
  return {{"stable", c.analysis.stable},
          {"worst_pole_margin", json_number(c.analysis.worst_pole_margin)},
          {"worst_pole",
           {json_number(c.analysis.worst_pole.real()), json_number(c.analysis.worst_pole.imag())}},
          {"hinf_db", hinf},
          {"hinf_db_total", json_number(c.analysis.hinf_db_total)},
          {"peak", json_vector(c.response.peak)}};
}

// The H∞ synthesis as `quell hinfsyn --json` spells it (docs/results-json.md).
void add_hinf(const HinfResult& h, json& r) {
  r["gamma"] = json_number(h.gamma);
  r["closed_loop_hinf"] = json_number(h.closed_loop_hinf);
  r["shift_used"] = json_number(h.shift_used);
  r["warnings"] = h.warnings;
}

json controller_json(const study::StudyController& k) {
  json r{{"type", k.type == study::ControllerSpec::Type::lqg ? "lqg" : "hinf"}};
  if (k.hinf) add_hinf(*k.hinf, r);
  r["controller_states"] = k.K.nx();
  r["designed_on_states"] = k.design_model.nx();
  r["plant_states"] = k.plant.nx();
  r["loop_outputs"] = k.loops.full_closed.analysis.disturbance_loop.output_names();
  r["loops"] = {{"FOL", loop_json(k.loops.full_open)},
                {"FCL", loop_json(k.loops.full_closed)},
                {"ROL", loop_json(k.loops.reduced_open)},
                {"RCL", loop_json(k.loops.reduced_closed)}};
  r["stable_on_full"] = k.loops.full_closed.analysis.stable;
  if (k.reduction_db) r["reduction_db"] = json_number(*k.reduction_db);
  r["peak_open"] = json_number(k.loops.full_open.response.peak(0));
  r["peak_closed"] = json_number(k.loops.full_closed.response.peak(0));
  if (const auto& red = k.reduced_controller)
    r["reduced_controller"] = {{"states", red->states},
                               {"error_bound", json_number(red->error_bound)},
                               {"stable", red->analysis.stable},
                               {"worst_pole_margin", json_number(red->analysis.worst_pole_margin)},
                               {"hinf_db", json_number(red->analysis.hinf_db.front())}};
  if (const auto& d = k.discretized)
    r["discretized"] = {{"states", d->loop.controller.nx()},
                        {"sample_time", json_number(d->sample_time)},
                        {"stable", d->loop.analysis.stable},
                        {"worst_pole_margin", json_number(d->loop.analysis.worst_pole_margin)},
                        {"hinf_db", json_number(d->loop.analysis.hinf_db.front())}};
  return r;
}

json peaks_json(const std::vector<TransmissibilityPeak>& peaks) {
  json list = json::array();
  for (const TransmissibilityPeak& p : peaks)
    list.push_back({{"f_hz", json_number(p.f_hz)},
                    {"magnitude", json_number(p.magnitude)},
                    {"db", json_number(p.db)}});
  return list;
}

json open_closed_peaks(const study::OpenClosedCurves& c) {
  return {{"open", peaks_json(c.open_peaks)}, {"closed", peaks_json(c.closed_peaks)}};
}

json vibration_json(const study::StudyVibration& v) {
  json r{{"quantity", v.quantity},
         {"input", v.input},
         {"output", v.output},
         {"harmonic_peaks", open_closed_peaks(v.harmonic)}};
  if (v.random) {
    r["random_peaks"] = open_closed_peaks(*v.random);
    r["random_peaks"]["band_hz"] = json_number(v.band_hz);
  }
  if (v.rms_open) r["rms_open"] = json_number(*v.rms_open);
  if (v.rms_closed) r["rms_closed"] = json_number(*v.rms_closed);
  return r;
}

json hardware_json(const study::StudyHardware& h) {
  json r = hardware_loop_json(h.loop);
  r["sample_time"] = json_number(h.sample_time);
  r["delay_samples"] = h.delay_samples;
  r["plant_states"] = h.plant_states;
  r["continuous_peak"] = json_number(h.continuous_peak);
  return r;
}

// The parameter values by name (physical units), then the delays (s).
json parameter_values(const UncertainModel& plant, const std::vector<double>& values) {
  json out = json::object();
  const std::vector<std::string> names = value_names(plant);
  for (std::size_t i = 0; i < values.size(); ++i) out[names[i]] = json_number(values[i]);
  return out;
}

// The robust stage, the margin spelled as `quell robstab PLANT --controller K --json`.
json robust_json(const study::StudyRobust& s) {
  json parameters = json::array();
  for (const UncertainParameter& p : s.plant.parameters)
    parameters.push_back({{"name", p.name},
                          {"nominal", json_number(p.nominal)},
                          {"lower", json_number(p.lower)},
                          {"upper", json_number(p.upper)}});
  for (const LoopDelay& d : s.plant.delays)
    parameters.push_back({{"name", d.name},
                          {"kind", "delay"},
                          {"max", json_number(d.max_delay)},
                          {"inputs", d.inputs}});
  json r{
      {"parameters", parameters},
      {"nominal_stable", s.nominal_stable},
      {"nominal_pole", {json_number(s.nominal_pole.real()), json_number(s.nominal_pole.imag())}}};
  if (const auto& st = s.stability) {
    const RobustStabilityMargin& m = st->margin;
    r["lower"] = json_number(m.lower);
    r["upper"] = json_number(m.upper);
    r["critical_frequency"] = json_number(m.critical_frequency);
    r["peak_mu_upper"] = json_number(m.mu.peak_upper);
    r["peak_mu_upper_frequency"] = json_number(m.mu.peak_upper_frequency);
    // Beside the grid's `lower`: certified over every frequency (null if not computed).
    r["certified_lower"] = m.certified ? json_number(m.certified->lower) : json(nullptr);
    r["destabilizing"] = parameter_values(s.plant, st->destabilizing);
    r["critical_pole"] = {json_number(st->critical_pole.real()),
                          json_number(st->critical_pole.imag())};
    r["axis_distance"] = json_number(st->axis_distance);
  }
  if (const auto& w = s.worst_case)
    r["worst_case"] = {{"gain", json_number(w->lower)},
                       {"frequency", json_number(w->lower_frequency)},
                       {"parameters", parameter_values(s.plant, w->worst)},
                       {"upper", json_number(w->upper)},
                       {"nominal", json_number(w->nominal)},
                       {"nominal_frequency", json_number(w->nominal_frequency)}};
  const MonteCarloResult& mc = s.monte_carlo;
  r["monte_carlo"] = {{"samples", mc.stable.size()},
                      {"stable", mc.stable_count},
                      {"stable_fraction", json_number(mc.stable_fraction())}};
  if (s.performance_rms_histogram.counts.size() > 0) {  // a stable sample with a finite RMS
    const GainDistribution& d = s.performance_rms_distribution;
    r["monte_carlo"]["performance_rms"] = {{"p50", json_number(d.median)},
                                           {"p95", json_number(d.p95)},
                                           {"max", json_number(d.max)},
                                           {"min", json_number(d.min)},
                                           {"mean", json_number(d.mean)}};
  }
  r["warnings"] = s.warnings;
  return r;
}

// The robust stage at each pose of the model array over the pose, and the worst one.
json robust_poses_json(const std::vector<study::RobustAtPose>& poses) {
  json list = json::array();
  for (const study::RobustAtPose& p : poses) {
    json entry = robust_json(p.robust);
    entry["pose"] = p.pose;
    list.push_back(std::move(entry));
  }
  return {{"poses", list}, {"worst_pose", study::worst_pose(poses)}};
}

}  // namespace

json results_json(const StudyResult& r) {
  json results{{"schema_version", kResultsSchemaVersion},
               {"title", r.spec.title},
               {"case_file", r.spec.file},
               {"model", model_json(r)}};
  if (r.identification)
    results["identify"] = identification_json(*r.identification, *r.spec.identify);
  if (r.reduction) results["reduction"] = reduction_json(*r.reduction);
  if (r.comparison) results["comparison"] = comparison_json(*r.comparison);
  if (r.controller) results["controller"] = controller_json(*r.controller);
  if (r.vibration) results["vibration"] = vibration_json(*r.vibration);
  if (r.hardware) results["hardware"] = hardware_json(*r.hardware);
  if (r.robust) results["robust"] = robust_json(*r.robust);
  if (!r.robust_poses.empty()) results["robust"].update(robust_poses_json(r.robust_poses));
  json list = json::array();
  for (const Figure& f : figure_list(r))
    list.push_back({{"file", f.file}, {"caption", f.caption}, {"section", f.section}});
  results["figures"] = list;
  return results;
}

}  // namespace quell::report
