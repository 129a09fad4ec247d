// report.html of a study: a one-screen summary a reader can act on (the model, what the
// controller achieves on the full plant, whether the actuators can deliver it, links to the
// sections), then thesis-style tables (modal frequencies as Table 3.2, normalized RMS as Tables
// 3.4–3.6, the closed-loop summary of sections 4.4–4.5) and the gnuplot figures inlined as SVG.
#include "report_html.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "signal_labels.hpp"

namespace quell::report {
namespace {

namespace fs = std::filesystem;
using study::StudyResult;

std::string html_escape(const std::string& text) {
  std::string escaped;
  for (const char ch : text) {
    switch (ch) {
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '&':
        escaped += "&amp;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += ch;
    }
  }
  return escaped;
}

// The <svg> element of a figure file (its XML prolog dropped), or "" when there is none.
std::string inline_svg(const fs::path& svg) {
  std::ifstream in(svg);
  if (!in) return "";
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::size_t start = s.find("<svg");
  return start == std::string::npos ? "" : s.substr(start);
}

// A number to 4 digits ("inf", "nan" as such).
std::string number(double value) { return fmt::format("{:.4g}", value); }

// A figure that may not have been computed: "-".
std::string optional_number(const std::optional<double>& value) {
  return value ? number(*value) : "-";
}

std::string joined(const std::vector<std::string>& names) {
  return html_escape(fmt::format("{}", fmt::join(names, ", ")));
}

// The section's figures, inline, with their captions.
std::string figures_of(const std::vector<Figure>& figures, std::string_view section,
                       const fs::path& dir) {
  std::string html;
  for (const Figure& f : figures)
    if (f.section == section)
      html += fmt::format("<figure>{}<figcaption>{} ({})</figcaption></figure>\n",
                          inline_svg(dir / f.file), html_escape(f.caption), html_escape(f.file));
  return html;
}

std::string model_sentence(const StudyResult& r) {
  const StateSpace& full = r.model.full.sys;
  return fmt::format("{}: {} modes, {} states ({} rigid modes); inputs {}; outputs {}",
                     html_escape(r.spec.model.source), r.model.modes.modes(), full.nx(),
                     r.model.full.rigid_modes, joined(full.input_names()),
                     joined(full.output_names()));
}

// What the controller achieves on the full plant, in words.
std::string controller_summary(const StudyResult& r) {
  const study::StudyController& k = *r.controller;
  const std::string unit = output_unit(r.model.specs, k.output);
  const LoopCase& closed = k.loops.full_closed;
  if (!closed.analysis.stable)
    return fmt::format(
        "<li><b>The controller does not work on the full plant</b>: designed on {} states, it "
        "leaves the full {}-state closed loop unstable (worst pole {:.4g}{:+.4g}j).</li>\n",
        k.design_model.nx(), k.plant.nx(), closed.analysis.worst_pole.real(),
        closed.analysis.worst_pole.imag());
  std::string html = fmt::format(
      "<li>On the full {}-state plant the controller ({} states, designed on {}) is stable and "
      "brings the peak of {} under the disturbance from {} to {} {} ({:.1f} % of the open "
      "loop)",
      k.plant.nx(), k.K.nx(), k.design_model.nx(), html_escape(k.output),
      number(k.loops.full_open.response.peak(0)), number(closed.response.peak(0)),
      html_escape(unit), 100.0 * k.peak_ratio);
  if (k.reduction_db)
    html += fmt::format("; its H&infin; norm from {} falls by {} dB", html_escape(k.input),
                        number(*k.reduction_db));
  return html + ".</li>\n";
}

// Whether the actuators can deliver the controller's requests, in words: what the continuous
// design asks of each control (the FCL's effort peaks) against what its actuator had.
std::string actuator_summary(const StudyResult& r) {
  const study::StudyController& k = *r.controller;
  const auto asked = [&](std::size_t j) {
    return k.loops.full_closed.response.peak(Eigen::Index(j) + 1);  // [performance; efforts]
  };
  if (!r.hardware) {
    std::vector<std::string> efforts;
    for (std::size_t j = 0; j < k.signals.controls.size(); ++j) {
      const std::string& name = k.plant.input_names()[std::size_t(k.signals.controls[j])];
      efforts.push_back(fmt::format("{} {} of {}", number(asked(j)),
                                    html_escape(input_unit(r.model.specs, name)),
                                    html_escape(name)));
    }
    return fmt::format(
        "<li>The closed loop asks at most {}; the case gives no actuators, so whether they can "
        "deliver it is not checked (add <code>hardware:</code>).</li>\n",
        fmt::join(efforts, ", "));
  }
  const study::StudyHardware& h = *r.hardware;
  std::string html;
  if (h.loop.diverged)
    html +=
        fmt::format("<li><b>The sampled loop with the hardware diverged</b> at t = {} s.</li>\n",
                    number(h.loop.diverged_at));
  for (std::size_t j = 0; j < h.loop.actuators.size(); ++j) {
    const hardware::ActuatorReport& a = h.loop.actuators[j];
    const std::string unit = h.motor[j] ? "N·m" : html_escape(input_unit(r.model.specs, a.control));
    const std::string what = h.motor[j] ? "motor" : "actuator";
    if (h.available[j] == 0.0) {
      html +=
          fmt::format("<li>{}: the controller asks up to {} {}; no limit is given for it.</li>\n",
                      html_escape(a.control), number(asked(j)), unit);
    } else if (a.feasible) {
      html += fmt::format(
          "<li>{}: the {} can deliver it: the controller asks up to {} {} (in the sampled loop "
          "{} {}), within the {} {} available.</li>\n",
          html_escape(a.control), what, number(asked(j)), unit, number(a.peak_request), unit,
          number(h.available[j]), unit);
    } else {
      html += fmt::format(
          "<li><b>{}: the {} cannot deliver it</b>: the controller asks up to {} {} in the "
          "continuous closed loop against at most {} {} available; in the sampled loop with the "
          "{} the request reaches {} {} and is cut {:.1f} % of the time{}.</li>\n",
          html_escape(a.control), what, number(asked(j)), unit, number(h.available[j]), unit, what,
          number(a.peak_request), unit, 100.0 * a.saturated_fraction,
          a.peak_rate > a.max_rate ? "; the joint also runs faster than the motor's speed range"
                                   : "");
    }
  }
  return html;
}

std::string summary_section(const StudyResult& r) {
  std::string html = fmt::format("<h2 id=\"summary\">Summary</h2>\n<ul>\n<li>Model: {}.</li>\n",
                                 model_sentence(r));
  if (r.reduction)
    html += fmt::format("<li>Reduced to {} states ({} rigid).</li>\n", r.reduction->reduced.order,
                        r.reduction->reduced.split.rigid.nx());
  if (r.controller) html += controller_summary(r) + actuator_summary(r);
  std::string links;
  for (const auto& [id, name] :
       std::vector<std::pair<std::string, std::string>>{{"model", "model"},
                                                        {"identify", "identification"},
                                                        {"reduction", "reduction"},
                                                        {"comparison", "comparison"},
                                                        {"controller", "controller"},
                                                        {"vibration", "vibration"},
                                                        {"hardware", "hardware"},
                                                        {"robust", "robust"}}) {
    const bool present =
        id == "model" || (id == "identify" && r.identification) ||
        (id == "reduction" && r.reduction) || (id == "comparison" && r.comparison) ||
        (id == "controller" && r.controller) || (id == "vibration" && r.vibration) ||
        (id == "hardware" && r.hardware) || (id == "robust" && r.robust);
    if (present)
      links += fmt::format("{}<a href=\"#{}\">{}</a>", links.empty() ? "" : " · ", id, name);
  }
  return html + "</ul>\n<p>Sections: " + links + "</p>\n";
}

std::string model_section(const StudyResult& r) {
  std::string html = fmt::format("<h2 id=\"model\">Model</h2>\n<p>{}.</p>\n", model_sentence(r));
  html += "<table><tr><th>mode</th><th>frequency [Hz]</th></tr>\n";
  const Vector f = r.model.modes.frequencies_hz();
  for (Eigen::Index k = 0; k < f.size(); ++k)
    html += fmt::format("<tr><td>{}</td><td>{}</td></tr>\n", k + 1, number(f(k)));
  return html + "</table>\n";
}

// The identified modes against the case model's (Ewins §7.2) and the MAC matrix.
std::string identify_section(const StudyResult& r) {
  const study::StudyIdentification& id = *r.identification;
  const study::IdentifySpec& spec = *r.spec.identify;
  std::string html = fmt::format(
      "<h2 id=\"identify\">Identification of the measured records</h2>\n<p>{} of {} record(s) "
      "({} samples at Ts = {} s; inputs {}; outputs {}): order {}; {} mode(s) selected by the "
      "stabilization diagram.</p>\n",
      std::array{"N4SID", "MOESP", "vector fitting", "ERA"}[std::size_t(spec.method)],
      std::max<std::size_t>(spec.data.size(), 1), id.samples, number(id.Ts), joined(spec.inputs),
      joined(spec.outputs), id.identified.order, id.diagram.selected.size());
  html +=
      "<table><tr><th>identified mode</th><th>frequency [Hz]</th><th>damping</th><th>model "
      "mode</th><th>model frequency [Hz]</th><th>model damping</th><th>frequency "
      "error</th><th>MAC</th></tr>\n";
  for (const study::ModePairing& p : id.pairs) {
    const IdentifiedMode& m = id.modes[std::size_t(p.identified)];
    html += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.3g} "
        "%</td><td>{:.3f}</td></tr>\n",
        p.identified + 1, number(m.frequency_hz), number(m.damping),
        id.model_modes[std::size_t(p.model)] + 1, number(id.model_frequencies_hz(p.model)),
        number(id.model_damping(p.model)), 100.0 * p.frequency_error, p.mac);
  }
  html +=
      "</table>\n<p>MAC matrix (rows: identified modes; columns: model "
      "modes):</p>\n<table><tr><th></th>";
  for (std::size_t j = 0; j < id.model_modes.size(); ++j)
    html += fmt::format("<th>{} ({} Hz)</th>", id.model_modes[j] + 1,
                        number(id.model_frequencies_hz(Eigen::Index(j))));
  html += "</tr>\n";
  for (Eigen::Index i = 0; i < id.mac.rows(); ++i) {
    html += fmt::format("<tr><th>{} ({} Hz)</th>", i + 1,
                        number(id.modes[std::size_t(i)].frequency_hz));
    for (Eigen::Index j = 0; j < id.mac.cols(); ++j)
      html += fmt::format("<td>{:.3f}</td>", id.mac(i, j));
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string reduction_section(const StudyResult& r) {
  const ReductionResult& red = r.reduction->reduced;
  std::string html = fmt::format(
      "<h2 id=\"reduction\">Model reduction</h2>\n<table><tr><th>order</th><th>rigid "
      "states</th><th>error bound 2&Sigma;&sigma;</th><th>H&infin; error</th><th>DC-gain "
      "error</th></tr>\n<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr></table>"
      "\n",
      red.order, red.split.rigid.nx(), optional_number(red.error_bound),
      optional_number(red.hinf_error), optional_number(red.dc_gain_error));
  for (const std::string& w : red.warnings)
    html += fmt::format("<p class=\"warning\">{}</p>\n", html_escape(w));
  return html;
}

std::string comparison_section(const StudyResult& r) {
  const study::StudyComparison& c = *r.comparison;
  std::string html = "<h2 id=\"comparison\">Comparison with the reference (thesis eq. 3-47)</h2>\n";
  if (c.errors) {
    html +=
        "<table><tr><th>model</th><th>RMS of model &minus; "
        "reference</th><th>normalized</th></tr>\n";
    for (std::size_t k = 0; k < c.models.size(); ++k)
      html += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n", html_escape(c.models[k]),
                          number(c.errors->rms(Eigen::Index(k))),
                          number(c.errors->normalized_rms(Eigen::Index(k))));
    html += "</table>\n";
  }
  return html;
}

// The thesis's closed-loop summary: FOL/FCL/ROL/RCL with stability, worst pole, the H∞ norm of
// each loop output and its peak under the disturbance.
std::string loops_table(const study::StudyController& k) {
  const std::vector<std::string>& outputs =
      k.loops.full_closed.analysis.disturbance_loop.output_names();
  std::string html = "<table><tr><th>loop</th><th>stable</th><th>worst pole</th>";
  for (const std::string& name : outputs)
    html += fmt::format("<th>H&infin; {} [dB]</th>", html_escape(name));
  for (const std::string& name : outputs)
    html += fmt::format("<th>peak {}</th>", html_escape(name));
  html += "</tr>\n";
  for (const auto& [name, loop] :
       std::vector<std::pair<const char*, const LoopCase*>>{{"FOL", &k.loops.full_open},
                                                            {"FCL", &k.loops.full_closed},
                                                            {"ROL", &k.loops.reduced_open},
                                                            {"RCL", &k.loops.reduced_closed}}) {
    const LoopAnalysis& a = loop->analysis;
    html += fmt::format("<tr><td>{}</td><td>{}</td><td>{} {:+.4g}j</td>", name,
                        a.stable ? "yes" : "no", number(a.worst_pole.real()), a.worst_pole.imag());
    for (const double v : a.hinf_db) html += fmt::format("<td>{}</td>", number(v));
    for (const double v : loop->response.peak) html += fmt::format("<td>{}</td>", number(v));
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string controller_section(const StudyResult& r) {
  const study::StudyController& k = *r.controller;
  std::string html = fmt::format(
      "<h2 id=\"controller\">Controller ({}, {} states, designed on {} states, verified on the "
      "full model)</h2>\n",
      k.hinf ? "H&infin; mixed sensitivity" : "LQG", k.K.nx(), k.design_model.nx());
  if (k.hinf) html += fmt::format("<p>&gamma; = {}</p>\n", number(k.hinf->gamma));
  html += loops_table(k);
  const std::string output = html_escape(k.output);
  if (const auto& red = k.reduced_controller)
    html += fmt::format(
        "<p>Reduced controller: {} states, on the full model {}, H&infin; {} = {} dB (bound "
        "‖K − K<sub>r</sub>‖&infin; ≤ {})</p>\n",
        red->states, red->analysis.stable ? "stable" : "UNSTABLE", output,
        number(red->analysis.hinf_db.front()), number(red->error_bound));
  if (const auto& d = k.discretized)
    html += fmt::format(
        "<p>Sampled controller: {} states, on the full model {}, H&infin; {} = {} "
        "dB</p>\n",
        d->loop.controller.nx(), d->loop.analysis.stable ? "stable" : "UNSTABLE", output,
        number(d->loop.analysis.hinf_db.front()));
  return html;
}

std::string peaks_table(const study::OpenClosedCurves& c) {
  std::string html =
      "<table><tr><th colspan=\"2\">open</th><th colspan=\"2\">closed</th></tr>\n<tr><th>"
      "frequency [Hz]</th><th>magnitude [dB]</th><th>frequency [Hz]</th><th>magnitude "
      "[dB]</th></tr>\n";
  const auto& a = c.open_peaks;
  const auto& b = c.closed_peaks;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    html += "<tr>";
    for (const auto* side : {&a, &b})
      html += i < side->size() ? fmt::format("<td>{}</td><td>{}</td>", number((*side)[i].f_hz),
                                             number((*side)[i].db))
                               : "<td></td><td></td>";
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string vibration_section(const StudyResult& r) {
  const study::StudyVibration& v = *r.vibration;
  std::string html = fmt::format(
      "<h2 id=\"vibration\">Vibration evaluation: {} (as thesis Table 2.3)</h2>\n<p>{} &rarr; "
      "{}, open (FOL) vs closed loop (FCL).</p>\n<h3>Harmonic</h3>\n",
      html_escape(v.quantity), html_escape(v.input), html_escape(v.output));
  html += peaks_table(v.harmonic);
  if (v.random) {
    html += "<h3>Random (H1 estimate from the disturbance run, Welch)</h3>\n";
    html += peaks_table(*v.random);
  }
  if (v.rms_open && v.rms_closed)
    html += fmt::format("<p>RMS of {}: open {}, closed {} {}.</p>\n", html_escape(v.output),
                        number(*v.rms_open), number(*v.rms_closed),
                        html_escape(output_unit(r.model.specs, v.output)));
  return html;
}

std::string hardware_section(const StudyResult& r) {
  const study::StudyHardware& h = *r.hardware;
  std::string html = fmt::format(
      "<h2 id=\"hardware\">Sampled loop with the hardware</h2>\n<p>Controller sampled at {} s, "
      "loop delay {} samples, {} plant states{}.</p>\n",
      number(h.sample_time), h.delay_samples, h.plant_states,
      h.loop.diverged ? ": <b>diverged</b>" : "");
  html +=
      "<table><tr><th>control</th><th>feasible</th><th>peak requested</th><th>peak "
      "applied</th><th>largest limit</th><th>worst request / limit</th><th>saturated</th></tr>\n";
  for (std::size_t j = 0; j < h.loop.actuators.size(); ++j) {
    const hardware::ActuatorReport& a = h.loop.actuators[j];
    html += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.1f} "
        "%</td></tr>\n",
        html_escape(a.control), a.feasible ? "yes" : "no", number(a.peak_request),
        number(a.peak_applied), h.available[j] > 0.0 ? number(h.available[j]) : "none",
        number(a.worst_ratio), 100.0 * a.saturated_fraction);
  }
  html += "</table>\n";
  for (std::size_t i = 0; i < h.loop.performance_names.size(); ++i)
    html +=
        fmt::format("<p>{}: peak {} (continuous loop {}), RMS {}.</p>\n",
                    html_escape(h.loop.performance_names[i]), number(h.loop.peak(Eigen::Index(i))),
                    number(h.continuous_peak), number(h.loop.rms(Eigen::Index(i))));
  return html;
}

// "NAME = value, ..." of an uncertain model's values (value_names).
std::string values_text(const UncertainModel& plant, const std::vector<double>& values) {
  std::vector<std::string> items;
  const std::vector<std::string> names = value_names(plant);
  for (std::size_t i = 0; i < values.size(); ++i)
    items.push_back(fmt::format("{} = {}", names[i], number(values[i])));
  return joined(items);
}

// One row of the model array over the pose: its analyses in a line.
std::string robust_pose_row(std::size_t index, const study::RobustAtPose& p) {
  const study::StudyRobust& s = p.robust;
  std::string margin = "none", destabilizing, worst = "none";
  if (const auto& st = s.stability) {
    margin = fmt::format("[{}, {}]", number(st->margin.lower), number(st->margin.upper));
    if (st->margin.certified)
      margin += fmt::format(" ({} certified)", number(st->margin.certified->lower));
    destabilizing = values_text(s.plant, st->destabilizing);
  }
  if (const auto& w = s.worst_case)
    worst = fmt::format("{} (nominal {})", number(w->lower), number(w->nominal));
  const MonteCarloResult& mc = s.monte_carlo;
  const std::string rms = s.performance_rms_histogram.counts.size() > 0
                              ? number(s.performance_rms_distribution.p95)
                              : "none";
  return fmt::format(
      "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{} of {}</td>"
      "<td>{}</td></tr>\n",
      index + 1, html_escape(p.pose),
      fmt::format("{}{} (pole {} ± {}j){}", s.nominal_stable ? "" : "<b>",
                  s.nominal_stable ? "stable" : "unstable", number(s.nominal_pole.real()),
                  number(std::abs(s.nominal_pole.imag())), s.nominal_stable ? "" : "</b>"),
      margin, destabilizing, worst, mc.stable_count, mc.stable.size(), rms);
}

// The model array over the pose: the same analyses of the same controller at each pose.
std::string robust_poses_section(const StudyResult& r) {
  const std::size_t worst = study::worst_pose(r.robust_poses);
  std::string html = fmt::format(
      "<h3>The controller at {} poses (the model array over the pose)</h3>\n<p>The model rebuilt "
      "at each pose (its modes and the LFT of the parameters), closed with the controller "
      "designed at the case's pose. The worst is pose {}, {}.</p>\n<table><tr><th></th>"
      "<th>pose</th><th>nominal loop</th><th>margin</th><th>destabilizing</th><th>worst-case "
      "gain of {} → {}</th><th>Monte Carlo stable</th><th>RMS of {}, 95th percentile</th></tr>\n",
      r.robust_poses.size(), worst + 1, html_escape(r.robust_poses[worst].pose),
      html_escape(r.controller->input), html_escape(r.controller->output),
      html_escape(r.controller->output));
  for (std::size_t i = 0; i < r.robust_poses.size(); ++i)
    html += robust_pose_row(i, r.robust_poses[i]);
  return html + "</table>\n";
}

}  // namespace

std::string robust_section(const StudyResult& r) {
  const study::StudyRobust& s = *r.robust;
  std::string html = "<h2 id=\"robust\">Robust stability over the uncertain parameters</h2>\n";
  html += "<table><tr><th>parameter</th><th>nominal</th><th>range</th></tr>\n";
  for (const UncertainParameter& p : s.plant.parameters)
    html += fmt::format("<tr><td>{}</td><td>{}</td><td>[{}, {}]</td></tr>\n", html_escape(p.name),
                        number(p.nominal), number(p.lower), number(p.upper));
  for (const LoopDelay& d : s.plant.delays)
    html += fmt::format("<tr><td>{} (loop delay, s)</td><td>0</td><td>[0, {}]</td></tr>\n",
                        html_escape(d.name), number(d.max_delay));
  html += "</table>\n";
  if (!s.stability) {
    html += "<p><b>The loop is unstable at the nominal values</b>: no margin.</p>\n";
  } else {
    const PhysicalRobustStability& st = *s.stability;
    html += fmt::format(
        "<p>Robust stability margin {} to {} on the frequency grid (stable for every parameter "
        "within its range grown by the margin about its nominal; ≥ 1: the whole ranges)",
        number(st.margin.lower), number(st.margin.upper));
    if (const auto& c = st.margin.certified)
      html += fmt::format(", {} certified over every frequency ({} intervals)", number(c->lower),
                          c->intervals);
    if (!s.plant.delays.empty())
      html +=
          "; the delays' covers scale with it: a margin k ≥ 1 holds for every delay up to k × "
          "its maximum";
    if (!st.destabilizing.empty()) {
      html += fmt::format("; unstable at {} (a pole at {} ± {}j, the critical {} rad/s)",
                          values_text(s.plant, st.destabilizing), number(st.critical_pole.real()),
                          number(std::abs(st.critical_pole.imag())),
                          number(st.margin.critical_frequency));
    }
    html += ".</p>\n";
  }
  if (const auto& w = s.worst_case) {
    html += fmt::format(
        "<p>Worst-case gain of {} → {}: {} at {} rad/s with {} (upper bound {}); nominal {} at "
        "{} rad/s.</p>\n",
        html_escape(r.controller->input), html_escape(r.controller->output), number(w->lower),
        number(w->lower_frequency), values_text(s.plant, w->worst), number(w->upper),
        number(w->nominal), number(w->nominal_frequency));
  }
  const MonteCarloResult& mc = s.monte_carlo;
  html += fmt::format("<p>Monte Carlo: {} of {} sampled plants stable ({})", mc.stable_count,
                      mc.stable.size(), number(mc.stable_fraction()));
  if (s.performance_rms_histogram.counts.size() > 0) {
    const GainDistribution& d = s.performance_rms_distribution;
    html += fmt::format(
        "; RMS of {} under the disturbance over the stable ones: median {}, 95th "
        "percentile {}, largest {}",
        html_escape(r.controller->output), number(d.median), number(d.p95), number(d.max));
  }
  html += ".</p>\n";
  for (const std::string& w : s.warnings)
    html += fmt::format("<p class=\"warning\">{}</p>\n", html_escape(w));
  if (!r.robust_poses.empty()) html += robust_poses_section(r);
  return html;
}

std::string report_html(const StudyResult& r, const std::vector<Figure>& figures,
                        const fs::path& dir) {
  const std::string title = html_escape(r.spec.title);
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{}</title>\n<style>body "
      "{{font-family: sans-serif; max-width: 1000px; margin: auto}} table {{border-collapse: "
      "collapse; margin: 8px 0}} td, th {{border: 1px solid #ccc; padding: 2px 8px; text-align: "
      "right}} .warning {{color: #a60}} figure {{margin: 12px 0}} figure svg {{width: 100%; "
      "height: auto; display: block}} figcaption {{color: #555; font-size: 90%}}</style>"
      "</head><body>\n<h1>{}</h1>\n",
      title, title);
  html += summary_section(r);
  html += model_section(r) + figures_of(figures, "model", dir);
  if (r.identification) html += identify_section(r) + figures_of(figures, "identify", dir);
  if (r.reduction) html += reduction_section(r) + figures_of(figures, "reduction", dir);
  if (r.comparison) html += comparison_section(r) + figures_of(figures, "comparison", dir);
  if (r.controller) html += controller_section(r) + figures_of(figures, "controller", dir);
  if (r.vibration) html += vibration_section(r) + figures_of(figures, "vibration", dir);
  if (r.hardware) html += hardware_section(r) + figures_of(figures, "hardware", dir);
  if (r.robust) html += robust_section(r) + figures_of(figures, "robust", dir);
  return html + "</body></html>\n";
}

}  // namespace quell::report
