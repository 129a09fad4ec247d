// The files of a study's report: models through quell/io (.mat), series as CSV, figures by
// gnuplot (quell/report/plots.hpp), results.json and report.html, all from the typed result.
#include "quell/report/write_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>

#include "quell/io/atomic_file.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/model_file.hpp"
#include "quell/report/figure_list.hpp"
#include "quell/report/plots.hpp"
#include "quell/report/results_json.hpp"
#include "report_html.hpp"
#include "signal_labels.hpp"

namespace quell::report {
namespace {

namespace fs = std::filesystem;
using Index = Eigen::Index;
using study::StudyResult;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void reduction_files(const study::StudyReduction& red, const fs::path& dir) {
  write_model(red.reduced.sys, dir / "reduced.mat");
  if (red.truncated) write_model(red.truncated->sys, dir / "truncated.mat");
  if (!red.gramians) return;
  hsv_figure(red.reduced.hsv, red.reduced.order - red.reduced.split.rigid.nx(), dir / "hsv.svg");
  const BalancedRealization& g = *red.gramians;
  gramian_figure(g.wo_diagonal, g.wc_diagonal, g.balanced_wo_diagonal, g.balanced_wc_diagonal,
                 dir / "gramians.svg");
}

void comparison_files(const StudyResult& r, const fs::path& dir) {
  const study::StudyComparison& c = *r.comparison;
  write_csv(dir / "excitation.csv", c.excitation);
  std::vector<Curve> curves;
  if (c.reference) {
    write_csv(dir / "reference.csv", *c.reference);
    curves.push_back({"reference", c.reference->values().col(c.reference->channel(c.output))});
  }
  for (std::size_t k = 0; k < c.models.size(); ++k)
    curves.push_back({c.models[k], c.responses[k].values().col(c.responses[k].channel(c.output))});
  line_figure(c.excitation.t(), curves, {.x = "t [s]", .y = output_label(r.model.specs, c.output)},
              dir / "responses.csv", dir / "tip.svg");
}

// Column j of a loop's response, or NaN where the loop was not simulated (unstable).
Vector response_column(const LoopCase& c, Index j, Index samples) {
  if (c.response.response.y.rows() != samples) return Vector::Constant(samples, kNaN);
  return c.response.response.y.col(j);
}

// The unit of the controls (one, or each distinct one).
std::string effort_unit(const StudyResult& r, const std::vector<std::string>& controls) {
  std::string units;
  for (const std::string& name : controls) {
    const std::string unit = input_unit(r.model.specs, name);
    if (units.find(unit) == std::string::npos) units += (units.empty() ? "" : ", ") + unit;
  }
  return units;
}

std::vector<std::string> control_names(const study::StudyController& k) {
  std::vector<std::string> names;
  for (const Index i : k.signals.controls) names.push_back(k.plant.input_names()[std::size_t(i)]);
  return names;
}

void controller_files(const StudyResult& r, const fs::path& dir) {
  const study::StudyController& k = *r.controller;
  write_csv(dir / "disturbance.csv", k.disturbance);
  write_model(k.K, dir / "controller.mat");
  write_model(k.loops.full_closed.analysis.disturbance_loop, dir / "closed_loop.mat");
  const std::vector<std::pair<const char*, const LoopCase*>> loops{
      {"FOL", &k.loops.full_open},
      {"FCL", &k.loops.full_closed},
      {"ROL", &k.loops.reduced_open},
      {"RCL", &k.loops.reduced_closed}};
  const Vector& t = k.disturbance.t();
  std::vector<Curve> tip, effort, sv;
  for (const auto& [name, loop] : loops) tip.push_back({name, response_column(*loop, 0, t.size())});
  const std::vector<std::string>& outputs =
      k.loops.full_closed.analysis.disturbance_loop.output_names();
  for (std::size_t j = 1; j < outputs.size(); ++j)
    for (const auto& [name, loop] : {loops[1], loops[3]})
      effort.push_back(
          {fmt::format("{} {}", name, outputs[j]), response_column(*loop, Index(j), t.size())});
  line_figure(t, tip, {.x = "t [s]", .y = output_label(r.model.specs, k.output)}, dir / "loops.csv",
              dir / "loops.svg");
  if (!effort.empty())
    line_figure(
        t, effort,
        {.x = "t [s]", .y = fmt::format("control effort [{}]", effort_unit(r, control_names(k)))},
        dir / "efforts.csv", dir / "efforts.svg");
  for (Index j = 0; j < Index(loops.size()); ++j)
    sv.push_back({loops[std::size_t(j)].first, 20.0 * k.loop_sigma.col(j).array().log10()});
  line_figure(k.f_hz, sv,
              {.x = "f [Hz]",
               .y = fmt::format("|T_yd| {} per {} [dB]", output_unit(r.model.specs, k.output),
                                input_unit(r.model.specs, k.input)),
               .log_x = true},
              dir / "loops_sigma.csv", dir / "loops_sigma.svg");
}

Vector decibels(const Vector& magnitude) { return 20.0 * magnitude.array().log10(); }

void vibration_files(const StudyResult& r, const fs::path& dir) {
  const study::StudyVibration& v = *r.vibration;
  const auto open_closed = [](const study::OpenClosedCurves& c) {
    return std::vector<Curve>{{"open loop (FOL)", decibels(c.open)},
                              {"closed loop (FCL)", decibels(c.closed)}};
  };
  line_figure(v.harmonic.f_hz, open_closed(v.harmonic),
              {.x = "f [Hz]", .y = v.quantity + " [dB]", .log_x = true}, dir / "harmonic.csv",
              dir / "harmonic.svg");
  if (v.random)
    line_figure(v.random->f_hz, open_closed(*v.random),
                {.x = "f [Hz]", .y = v.quantity + " (H1 estimate) [dB]", .log_x = true},
                dir / "random.csv", dir / "random.svg");
  if (v.psd) {
    const std::string unit = output_unit(r.model.specs, v.output);
    const std::string squared =
        unit.find(' ') == std::string::npos && unit.front() != '(' ? unit + "²" : "(" + unit + ")²";
    line_figure(v.psd->f_hz,
                {{"open loop (FOL)", v.psd->open}, {"closed loop (FCL)", v.psd->closed}},
                {.x = "f [Hz]",
                 .y = fmt::format("PSD of {} [{}/Hz]", v.output, squared),
                 .log_x = true,
                 .log_y = true},
                dir / "psd.csv", dir / "psd.svg");
  }
}

// A limit as a curve: NaN (not drawn) where there is none.
Vector drawn_limit(const Vector& limit, double sign) {
  return limit.unaryExpr([sign](double v) {
    return std::isfinite(v) ? sign * v : std::numeric_limits<double>::quiet_NaN();
  });
}

void hardware_files(const StudyResult& r, const fs::path& dir) {
  const study::StudyHardware& h = *r.hardware;
  const hardware::HardwareLoopResult& loop = h.loop;
  std::vector<Curve> curves;
  for (std::size_t j = 0; j < loop.control_names.size(); ++j) {
    const Index c = Index(j);
    const std::string& name = loop.control_names[j];
    curves.push_back({"requested " + name, loop.requested.col(c)});
    curves.push_back({"applied " + name, loop.applied.col(c)});
    curves.push_back({"+limit " + name, drawn_limit(loop.limit.col(c), 1.0)});
    curves.push_back({"-limit " + name, drawn_limit(loop.limit.col(c), -1.0)});
  }
  // The y range is ±3× the largest limit, so that the envelope stays readable when the
  // requests run far beyond it (their peaks are in the table).
  const double largest = h.largest_limit;
  line_figure(
      loop.t, curves,
      {.x = "t [s]",
       .y = fmt::format("control effort [{}]", effort_unit(r, loop.control_names)),
       .settings =
           largest > 0.0 ? fmt::format("set yrange [{}:{}]\n", -3.0 * largest, 3.0 * largest) : ""},
      dir / "hardware_effort.csv", dir / "hardware_effort.svg");
  line_figure(loop.t,
              {{"continuous loop (FCL)", h.continuous},
               {"sampled loop with the hardware", loop.performance.col(0)}},
              {.x = "t [s]", .y = output_label(r.model.specs, r.controller->output)},
              dir / "hardware_output.csv", dir / "hardware_output.svg");
}

// The identified frequencies as the targets file of `quell update` (docs/update-targets.md),
// each paired with its model mode by number (`pairing: mode`, rigid modes counted as `quell
// modal` numbers them): every decaying identified mode, and of two paired with one model mode the
// one nearer in frequency.
std::string update_targets(const study::StudyIdentification& id, const std::string& case_file) {
  std::map<Index, const study::ModePairing*> nearest;
  for (const study::ModePairing& p : id.pairs) {
    if (id.modes[std::size_t(p.identified)].damping <= 0.0) continue;
    const auto [it, added] = nearest.emplace(p.model, &p);
    if (!added && std::abs(p.frequency_error) < std::abs(it->second->frequency_error))
      it->second = &p;
  }
  std::string text = fmt::format(
      "# The frequencies identified by the identify: stage of quell run, case {},\n"
      "# each paired with the case model's mode nearest in frequency (docs/update-targets.md):\n"
      "#   quell update STRUCTURE --targets this-file --parameters ...\n"
      "pairing: mode\ntargets:\n",
      case_file);
  for (const auto& [model, p] : nearest)
    text += fmt::format("  - {{frequency: {:.10g}, mode: {}}}  # MAC {:.4f}\n",
                        id.modes[std::size_t(p->identified)].frequency_hz,
                        id.model_modes[std::size_t(model)] + 1, p->mac);
  return text;
}

void identification_files(const StudyResult& r, const fs::path& dir) {
  const study::StudyIdentification& id = *r.identification;
  write_model(id.identified.model, dir / "identified.mat");
  if (!id.pairs.empty())
    write_text_atomically(dir / "update_targets.yaml", update_targets(id, r.spec.file));
  if (!id.diagram.orders.empty())
    stabilization_figure(id.diagram, dir / "stabilization.csv", dir / "stabilization.svg");
  std::vector<Panel> panels;
  for (const study::FrequencyResponsePair& pair : id.frf)
    panels.push_back({fmt::format("{} → {}", pair.input, pair.output),
                      {{"measured", pair.measured},
                       {"identified model", pair.identified},
                       {"case model", pair.model}}});
  const Index outputs = Index(r.spec.identify->outputs.size());
  line_grid_figure(id.f_hz, panels, outputs,
                   {.x = "f [Hz]", .y = "|H| (output per input)", .log_y = true},
                   dir / "identify_frf.csv", dir / "identify_frf.svg");
}

// The worst case against the nominal: σ̄ of the closed loop's disturbance → output channel.
void worst_case_figure(const StudyResult& r, const WorstCaseGain& w, const fs::path& dir) {
  const std::string &input = r.controller->input, &output = r.controller->output;
  line_figure(
      w.frequency,
      {{"nominal", w.nominal_sigma}, {"worst case", w.worst_sigma}, {"upper bound", w.upper_sigma}},
      {.x = "ω [rad/s]",
       .y = fmt::format("closed loop |{} / {}| [{}/{}]", output, input,
                        output_unit(r.model.specs, output), input_unit(r.model.specs, input)),
       .log_x = true,
       .log_y = true},
      dir / "worst_case.csv", dir / "worst_case.svg");
}

// The histogram of the output's RMS over the stable Monte-Carlo plants, as bars.
void rms_histogram_figure(const StudyResult& r, const study::Histogram& h, const fs::path& dir) {
  const Eigen::Index bins = h.counts.size();
  const Vector centres = 0.5 * (h.edges.head(bins) + h.edges.tail(bins));
  line_figure(centres, {{"stable samples", h.counts}},
              {.x = fmt::format("RMS of {} under the disturbance",
                                output_label(r.model.specs, r.controller->output)),
               .y = "samples",
               .style = "boxes",
               .settings = fmt::format("set style fill solid 0.6\nset boxwidth {:.17g} absolute\n",
                                       h.edges(1) - h.edges(0))},
              dir / "rms_histogram.csv", dir / "rms_histogram.svg");
}

// The margin's bounds at each pose of the model array over the pose (0 where the nominal loop is
// unstable; an upper bound of inf, no destabilizing Δ found, is left out).
void robust_poses_figure(const std::vector<study::RobustAtPose>& poses, const fs::path& dir) {
  const Eigen::Index n = Eigen::Index(poses.size());
  Vector lower = Vector::Zero(n), upper = Vector::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i)
    if (const auto& st = poses[std::size_t(i)].robust.stability) {
      lower(i) = st->margin.lower;
      upper(i) = std::isfinite(st->margin.upper) ? st->margin.upper
                                                 : std::numeric_limits<double>::quiet_NaN();
    }
  line_figure(
      Vector::LinSpaced(n, 1.0, double(n)), {{"lower bound", lower}, {"upper bound", upper}},
      {.x = "pose (as in the table)", .y = "robust stability margin", .style = "linespoints"},
      dir / "robust_poses.csv", dir / "robust_poses.svg");
}

void robust_files(const StudyResult& r, const fs::path& dir) {
  const study::StudyRobust& s = *r.robust;
  if (s.stability) {
    const MussvFrequencyResult& mu = s.stability->margin.mu;
    line_figure(mu.frequency, {{"upper bound", mu.upper}, {"lower bound", mu.lower}},
                {.x = "ω [rad/s]", .y = "μ", .log_x = true}, dir / "mu.csv", dir / "mu.svg");
  }
  if (s.worst_case) worst_case_figure(r, *s.worst_case, dir);
  if (s.performance_rms_histogram.counts.size() > 0)
    rms_histogram_figure(r, s.performance_rms_histogram, dir);
  if (!r.robust_poses.empty()) robust_poses_figure(r.robust_poses, dir);
}

}  // namespace

void write_report(const StudyResult& r, const fs::path& dir) {
  write_model(r.model.full.sys, dir / "full.mat");
  mode_shape_figure(r.model.modes, kModeShapes, dir / "mode_shapes.csv", dir / "mode_shapes.svg");
  if (r.identification) identification_files(r, dir);
  if (r.reduction) reduction_files(*r.reduction, dir);
  if (r.comparison) comparison_files(r, dir);
  if (r.controller) controller_files(r, dir);
  if (r.vibration) vibration_files(r, dir);
  if (r.hardware) hardware_files(r, dir);
  if (r.robust) robust_files(r, dir);
  write_text_atomically(dir / "results.json", results_json(r).dump(2) + "\n");
  write_text_atomically(dir / "report.html", report_html(r, figure_list(r), dir));
}

}  // namespace quell::report
