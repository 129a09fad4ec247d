// The report of `quell run`: thesis-style tables (modal frequencies as Table 3.2, normalized RMS
// as Tables 3.4–3.6, the closed-loop summary) and gnuplot figures inlined as SVG.
#include "report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "gnuplot.hpp"
#include "quell/base/error.hpp"
#include "quell/io/csv.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void write_report_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  require<FileError>(bool(out), "{}: cannot write it", path.string());
}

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

// Text inside a gnuplot single-quoted string (a quote is doubled).
std::string gnuplot_text(const std::string& text) {
  std::string quoted;
  for (const char ch : text) quoted += ch == '\'' ? std::string("''") : std::string(1, ch);
  return quoted;
}

// A number to 4 digits; the strings of json_number ("inf", "nan") and anything else as text.
std::string number(const json& value) {
  if (value.is_number()) return fmt::format("{:.4g}", value.get<double>());
  return value.is_string() ? html_escape(value.get<std::string>()) : value.dump();
}

// A field that may be absent or null (a figure that could not be computed): "-".
std::string optional_number(const json& object, const char* key) {
  return object.contains(key) && !object[key].is_null() ? number(object[key]) : "-";
}

std::string joined(const json& names) {
  return html_escape(fmt::format("{}", fmt::join(names.get<std::vector<std::string>>(), ", ")));
}

// The section's figures, inline, with their captions.
std::string figures_of(const Figures& figures, std::string_view section, const fs::path& dir) {
  std::string html;
  for (const Figure& f : figures)
    if (f.section == section)
      html += fmt::format("<figure>{}<figcaption>{} ({})</figcaption></figure>\n",
                          inline_svg(dir / f.file), html_escape(f.caption), html_escape(f.file));
  return html;
}

std::string model_section(const json& model) {
  std::string html = fmt::format(
      "<h2>Model</h2>\n<p>{}: {} modes, {} states ({} rigid modes); inputs {}; outputs {}.</p>\n",
      html_escape(model["source"].get<std::string>()), model["modes"].get<int>(),
      model["states"].get<int>(), model["rigid_modes"].get<int>(), joined(model["inputs"]),
      joined(model["outputs"]));
  html += "<table><tr><th>mode</th><th>frequency [Hz]</th></tr>\n";
  int k = 1;
  for (const auto& f : model["frequencies_hz"])
    html += fmt::format("<tr><td>{}</td><td>{}</td></tr>\n", k++, number(f));
  return html + "</table>\n";
}

std::string reduction_section(const json& red) {
  std::string html = fmt::format(
      "<h2>Model reduction</h2>\n<table><tr><th>order</th><th>rigid states</th><th>error bound "
      "2&Sigma;&sigma;</th><th>H&infin; error</th><th>DC-gain error</th></tr>\n<tr><td>{}</td>"
      "<td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr></table>\n",
      red["order"].get<int>(), red["rigid_states"].get<int>(), optional_number(red, "error_bound"),
      optional_number(red, "hinf_error"), optional_number(red, "dc_gain_error"));
  for (const auto& w : red["warnings"])
    html += fmt::format("<p class=\"warning\">{}</p>\n", html_escape(w.get<std::string>()));
  return html;
}

std::string comparison_section(const json& cmp) {
  std::string html = "<h2>Comparison with the reference (thesis eq. 3-47)</h2>\n";
  if (cmp.contains("normalized_rms")) {
    html +=
        "<table><tr><th>model</th><th>RMS of model &minus; "
        "reference</th><th>normalized</th></tr>\n";
    for (const auto& row : cmp["normalized_rms"])
      html += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                          html_escape(row["model"].get<std::string>()), number(row["rms"]),
                          number(row["normalized_rms"]));
    html += "</table>\n";
  }
  return html;
}

// The thesis's closed-loop summary: FOL/FCL/ROL/RCL with stability, worst pole, the H∞ norm of
// each loop output and its peak under the disturbance.
std::string loops_table(const json& loops, const json& outputs) {
  std::string html = "<table><tr><th>loop</th><th>stable</th><th>worst pole</th>";
  for (const auto& name : outputs)
    html += fmt::format("<th>H&infin; {} [dB]</th>", html_escape(name.get<std::string>()));
  for (const auto& name : outputs)
    html += fmt::format("<th>peak {}</th>", html_escape(name.get<std::string>()));
  html += "</tr>\n";
  for (const char* loop : {"FOL", "FCL", "ROL", "RCL"}) {
    const json& l = loops[loop];
    html += fmt::format("<tr><td>{}</td><td>{}</td><td>{} {:+.4g}j</td>", loop,
                        l["stable"].get<bool>() ? "yes" : "no", number(l["worst_pole"][0]),
                        l["worst_pole"][1].get<double>());
    for (const auto& v : l["hinf_db"]) html += fmt::format("<td>{}</td>", number(v));
    for (const auto& v : l["peak"]) html += fmt::format("<td>{}</td>", number(v));
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string controller_section(const json& k) {
  std::string html = fmt::format(
      "<h2>Controller ({}, {} states, designed on {} states, verified on the full model)</h2>\n",
      k["type"].get<std::string>() == "hinf" ? "H&infin; mixed sensitivity" : "LQG",
      k["controller_states"].get<int>(), k["designed_on_states"].get<int>());
  if (k.contains("gamma")) html += fmt::format("<p>&gamma; = {}</p>\n", number(k["gamma"]));
  html += loops_table(k["loops"], k["loop_outputs"]);
  for (const char* key : {"reduced_controller", "discretized"}) {
    if (!k.contains(key)) continue;
    const json& v = k[key];
    html += fmt::format(
        "<p>{}: {} states, on the full model {}, H&infin; {} = {} dB{}</p>\n",
        key == std::string("discretized") ? "Sampled controller" : "Reduced controller",
        v["states"].get<int>(), v["stable"].get<bool>() ? "stable" : "UNSTABLE",
        html_escape(k["loop_outputs"][0].get<std::string>()), number(v["hinf_db"]),
        v.contains("error_bound")
            ? fmt::format(" (bound ‖K − K<sub>r</sub>‖&infin; ≤ {})", number(v["error_bound"]))
            : "");
  }
  return html;
}

std::string peaks_table(const json& peaks, const char* open, const char* closed) {
  std::string html = fmt::format(
      "<table><tr><th colspan=\"2\">{}</th><th colspan=\"2\">{}</th></tr>\n<tr><th>frequency "
      "[Hz]</th><th>magnitude [dB]</th><th>frequency [Hz]</th><th>magnitude [dB]</th></tr>\n",
      open, closed);
  const json& a = peaks[open];
  const json& b = peaks[closed];
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    html += "<tr>";
    for (const json* side : {&a, &b})
      html += i < side->size() ? fmt::format("<td>{}</td><td>{}</td>", number((*side)[i]["f_hz"]),
                                             number((*side)[i]["db"]))
                               : "<td></td><td></td>";
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string vibration_section(const json& v) {
  std::string html = fmt::format(
      "<h2>Vibration evaluation: {} (as thesis Table 2.3)</h2>\n<p>{} &rarr; {}, open (FOL) vs "
      "closed loop (FCL).</p>\n<h3>Harmonic</h3>\n",
      html_escape(v["quantity"].get<std::string>()), html_escape(v["input"].get<std::string>()),
      html_escape(v["output"].get<std::string>()));
  html += peaks_table(v["harmonic_peaks"], "open", "closed");
  if (v.contains("random_peaks")) {
    html += "<h3>Random (H1 estimate from the disturbance run, Welch)</h3>\n";
    html += peaks_table(v["random_peaks"], "open", "closed");
  }
  if (v.contains("rms_open"))
    html += fmt::format("<p>RMS of {}: open {}, closed {}.</p>\n",
                        html_escape(v["output"].get<std::string>()), number(v["rms_open"]),
                        number(v["rms_closed"]));
  return html;
}

std::string hardware_section(const json& h) {
  std::string html = fmt::format(
      "<h2>Sampled loop with the hardware</h2>\n<p>Controller sampled at {} s, loop delay {} "
      "samples, {} plant states{}.</p>\n",
      number(h["sample_time"]), h["delay_samples"].get<int>(), h["plant_states"].get<int>(),
      h["diverged"].get<bool>() ? ": <b>diverged</b>" : "");
  html +=
      "<table><tr><th>control</th><th>feasible</th><th>peak requested</th><th>peak "
      "applied</th><th>worst request / limit</th><th>saturated</th></tr>\n";
  for (const auto& a : h["actuators"])
    html += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.1f} %</td></tr>\n",
        html_escape(a["control"].get<std::string>()), a["feasible"].get<bool>() ? "yes" : "no",
        number(a["peak_request"]), number(a["peak_applied"]), number(a["worst_ratio"]),
        100.0 * a["saturated_fraction"].get<double>());
  html += "</table>\n";
  for (const auto& [name, peak] : h["peak"].items())
    html += fmt::format("<p>{}: peak {} (continuous loop {}), RMS {}.</p>\n", html_escape(name),
                        number(peak), number(h["continuous_peak"]), number(h["rms"][name]));
  return html;
}

}  // namespace

void line_figure(const Vector& x, const std::vector<Curve>& curves, const Axes& axes,
                 const fs::path& csv, const fs::path& svg) {
  Matrix columns(x.size(), Eigen::Index(curves.size()) + 1);
  columns.col(0) = x;
  std::vector<std::string> header{axes.x};
  for (std::size_t k = 0; k < curves.size(); ++k) {
    columns.col(Eigen::Index(k) + 1) = curves[k].y;
    header.push_back(curves[k].name);
  }
  write_csv(csv, header, columns);
  std::string plot = "plot ";
  for (std::size_t k = 0; k < curves.size(); ++k)
    plot += fmt::format("{}'{}' every ::1 using 1:{} with {} lw {} title '{}'", k ? ", " : "",
                        gnuplot_text(csv.string()), k + 2, axes.style, k == 0 ? 2.0 : 1.2,
                        gnuplot_text(curves[k].name));
  run_gnuplot(svg_terminal() + fmt::format("set output '{}'\n", gnuplot_text(svg.string())) +
              "set datafile separator ','\nset datafile missing 'nan'\nset key top right "
              "noenhanced\nset grid\n" +
              axes.settings +
              fmt::format("set xlabel '{}' noenhanced\nset ylabel '{}' noenhanced\n",
                          gnuplot_text(axes.x), gnuplot_text(axes.y)) +
              (axes.log_x ? "set logscale x\n" : "") + (axes.log_y ? "set logscale y\n" : "") +
              plot + "\n");
}

void gramian_figure(const Vector& wo_diagonal, const Vector& wc_diagonal,
                    const Vector& balanced_wo_diagonal, const Vector& balanced_wc_diagonal,
                    const fs::path& svg) {
  const auto bars = [](const Vector& wo, const Vector& wc) {
    std::string data;
    for (int pass = 0; pass < 2; ++pass) {
      const Vector& v = pass == 0 ? wo : wc;
      for (Eigen::Index k = 0; k < v.size(); ++k)
        data += fmt::format("{} {:.17g}\n", double(k + 1) + (pass == 0 ? -0.2 : 0.2), v(k));
      data += "e\n";
    }
    return data;
  };
  const std::string plot =
      "plot '-' using 1:2 with boxes lc rgb '#1f77b4' title 'observability', '-' using 1:2 with "
      "boxes lc rgb '#ff7f0e' title 'controllability'\n";
  run_gnuplot(svg_terminal(1000, 420) +
              fmt::format("set output '{}'\n", gnuplot_text(svg.string())) +
              "set multiplot layout 1,2\nset logscale y\nset style fill solid 0.8\nset boxwidth "
              "0.4\nset xlabel 'state'\nset ylabel 'Gramian diagonal'\nset key top right\n"
              "set title 'unbalanced (modal coordinates)'\n" +
              plot + bars(wo_diagonal, wc_diagonal) + "set title 'balanced'\n" + plot +
              bars(balanced_wo_diagonal, balanced_wc_diagonal) + "unset multiplot\n");
}

void mode_shape_figure(const ModalModel& modes, Eigen::Index count, const fs::path& csv,
                       const fs::path& svg) {
  const Eigen::Index n = std::min(count, modes.modes());
  const Vector dof =
      Vector::LinSpaced(Eigen::Index(modes.dofs().size()), 1.0, double(modes.dofs().size()));
  std::vector<Curve> curves;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Vector row = modes.rows().col(k);
    const double scale = row.cwiseAbs().maxCoeff();
    curves.push_back({fmt::format("mode {} ({:.4g} Hz)", k + 1, modes.frequencies_hz()(k)),
                      scale > 0.0 ? Vector(row / scale) : row});
  }
  std::string xtics;
  for (std::size_t i = 0; i < modes.dofs().size(); ++i)
    xtics += fmt::format("{}'{}' {}", i ? ", " : "", gnuplot_text(modes.dofs()[i]), i + 1);
  line_figure(
      dof, curves,
      {.x = "master DOF",
       .y = "mode row (scaled to max 1)",
       .style = "linespoints",
       .settings = fmt::format("set xtics ({}) noenhanced\nset key outside right\n", xtics)},
      csv, svg);
}

void hsv_figure(const Vector& hsv, Eigen::Index kept, const fs::path& svg) {
  std::string data;
  for (Eigen::Index k = 0; k < hsv.size(); ++k)
    data += fmt::format("{} {:.17g} {}\n", k + 1, hsv(k), k < kept ? 0 : 1);
  run_gnuplot(
      svg_terminal(900, 400) + fmt::format("set output '{}'\n", gnuplot_text(svg.string())) +
      "set logscale y\nset style fill solid 0.8\nset boxwidth 0.8\n"
      "set xlabel 'balanced state'\nset ylabel 'Hankel singular value'\n"
      "set palette defined (0 '#1f77b4', 1 '#bbbbbb')\nunset colorbox\n"
      "plot '-' using 1:2:3 with boxes lc palette title 'kept (blue) / discarded (grey)'\n" +
      data + "e\n");
}

void response_figure(const Vector& t, const std::vector<TimeSeries>& responses,
                     const std::vector<std::string>& names, const std::string& output,
                     const fs::path& csv, const fs::path& svg) {
  std::vector<Curve> curves;
  for (std::size_t k = 0; k < responses.size(); ++k)
    curves.push_back({names[k], responses[k].values().col(responses[k].channel(output))});
  line_figure(t, curves, {.x = "t", .y = output}, csv, svg);
}

void write_report(json results, const Figures& figures, const fs::path& dir) {
  json list = json::array();
  for (const Figure& f : figures)
    list.push_back({{"file", f.file}, {"caption", f.caption}, {"section", f.section}});
  results["figures"] = list;
  write_report_text(dir / "results.json", results.dump(2) + "\n");
  const std::string title = html_escape(results["title"].get<std::string>());
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{}</title>\n<style>body "
      "{{font-family: sans-serif; max-width: 1000px; margin: auto}} table {{border-collapse: "
      "collapse; margin: 8px 0}} td, th {{border: 1px solid #ccc; padding: 2px 8px; text-align: "
      "right}} .warning {{color: #a60}} figure {{margin: 12px 0}} figure svg {{width: 100%; "
      "height: auto; display: block}} figcaption {{color: #555; font-size: 90%}}</style>"
      "</head><body>\n<h1>{}</h1>\n",
      title, title);
  html += model_section(results["model"]) + figures_of(figures, "model", dir);
  const std::vector<std::pair<const char*, std::string (*)(const json&)>> sections{
      {"reduction", reduction_section},
      {"comparison", comparison_section},
      {"controller", controller_section},
      {"vibration", vibration_section},
      {"hardware", hardware_section}};
  for (const auto& [key, section] : sections)
    if (results.contains(key)) html += section(results[key]) + figures_of(figures, key, dir);
  write_report_text(dir / "report.html", html + "</body></html>\n");
}

}  // namespace quell::cli
