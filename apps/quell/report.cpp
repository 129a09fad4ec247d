// The report of `quell run`: thesis-style tables (modal frequencies as Table 3.2, normalized RMS
// as Tables 3.4–3.6, the closed-loop summary) and gnuplot figures inlined as SVG.
#include "report.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "gnuplot.hpp"
#include "quell/base/error.hpp"
#include "quell/io/csv.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void write_text(const fs::path& path, const std::string& text) {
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

std::string number(const json& value) {
  return value.is_number() ? fmt::format("{:.4g}", value.get<double>()) : value.dump();
}

std::string model_section(const json& model) {
  std::string html = fmt::format(
      "<h2>Model</h2>\n<p>{}: {} modes, {} states ({} rigid modes); inputs {}; outputs {}.</p>\n",
      html_escape(model["source"].get<std::string>()), model["modes"].get<int>(),
      model["states"].get<int>(), model["rigid_modes"].get<int>(),
      html_escape(
          fmt::format("{}", fmt::join(model["inputs"].get<std::vector<std::string>>(), ", "))),
      html_escape(
          fmt::format("{}", fmt::join(model["outputs"].get<std::vector<std::string>>(), ", "))));
  html += "<table><tr><th>mode</th><th>frequency [Hz]</th></tr>\n";
  int k = 1;
  for (const auto& f : model["frequencies_hz"])
    html += fmt::format("<tr><td>{}</td><td>{}</td></tr>\n", k++, number(f));
  return html + "</table>\n";
}

std::string reduction_section(const json& red, const fs::path& dir) {
  std::string html = fmt::format(
      "<h2>Model reduction</h2>\n<table><tr><th>order</th><th>rigid states</th><th>error bound "
      "2&Sigma;&sigma;</th><th>H&infin; error</th><th>DC-gain error</th></tr>\n<tr><td>{}</td>"
      "<td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr></table>\n",
      red["order"].get<int>(), red["rigid_states"].get<int>(),
      red.contains("error_bound") ? number(red["error_bound"]) : "-",
      red.contains("hinf_error") ? number(red["hinf_error"]) : "-", number(red["dc_gain_error"]));
  for (const auto& w : red["warnings"])
    html += fmt::format("<p class=\"warning\">{}</p>\n", html_escape(w.get<std::string>()));
  return html + inline_svg(dir / "hsv.svg");
}

std::string comparison_section(const json& cmp, const fs::path& dir) {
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
  return html + inline_svg(dir / "tip.svg");
}

std::string controller_section(const json& k, const fs::path& dir) {
  std::string html = fmt::format(
      "<h2>Controller (LQG, designed on {} states, verified on the full model)</h2>\n"
      "<table><tr><th>stable on the full model</th><th>worst pole Re</th><th>H&infin; open</th>"
      "<th>H&infin; closed</th><th>reduction [dB]</th><th>peak open</th><th>peak closed</th></tr>\n"
      "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr></"
      "table>\n",
      k["designed_on_states"].get<int>(), k["stable_on_full"].get<bool>() ? "yes" : "NO",
      number(k["worst_pole_real_part"]), k.contains("hinf_open") ? number(k["hinf_open"]) : "-",
      k.contains("hinf_closed") ? number(k["hinf_closed"]) : "-",
      k.contains("reduction_db") ? number(k["reduction_db"]) : "-",
      k.contains("peak_open") ? number(k["peak_open"]) : "-",
      k.contains("peak_closed") ? number(k["peak_closed"]) : "-");
  return html + inline_svg(dir / "closed_loop.svg");
}

}  // namespace

void hsv_figure(const Vector& hsv, Eigen::Index kept, const fs::path& svg) {
  std::string data;
  for (Eigen::Index k = 0; k < hsv.size(); ++k)
    data += fmt::format("{} {:.17g} {}\n", k + 1, hsv(k), k < kept ? 0 : 1);
  run_gnuplot(
      svg_terminal(900, 400) + fmt::format("set output '{}'\n", svg.string()) +
      "set logscale y\nset style fill solid 0.8\nset boxwidth 0.8\n"
      "set xlabel 'balanced state'\nset ylabel 'Hankel singular value'\n"
      "set palette defined (0 '#1f77b4', 1 '#bbbbbb')\nunset colorbox\n"
      "plot '-' using 1:2:3 with boxes lc palette title 'kept (blue) / discarded (grey)'\n" +
      data + "e\n");
}

void response_figure(const Vector& t, const std::vector<TimeSeries>& responses,
                     const std::vector<std::string>& names, const std::string& output,
                     const fs::path& csv, const fs::path& svg) {
  Matrix columns(t.size(), Eigen::Index(responses.size()) + 1);
  columns.col(0) = t;
  for (std::size_t k = 0; k < responses.size(); ++k)
    columns.col(Eigen::Index(k) + 1) = responses[k].values().col(responses[k].channel(output));
  std::vector<std::string> header{"t"};
  header.insert(header.end(), names.begin(), names.end());
  write_csv(csv, header, columns);
  std::string plot = "plot ";
  for (std::size_t k = 0; k < names.size(); ++k)
    plot += fmt::format("{}'{}' every ::1 using 1:{} with lines lw {} title '{}'", k ? ", " : "",
                        csv.string(), k + 2, k == 0 ? 2.5 : 1.2, names[k]);
  run_gnuplot(svg_terminal() + fmt::format("set output '{}'\n", svg.string()) +
              "set datafile separator ','\nset key top left noenhanced\nset xlabel 't [s]'\n" +
              fmt::format("set ylabel '{}'\n", output) + plot + "\n");
}

void write_report(const json& results, const fs::path& dir) {
  write_text(dir / "results.json", results.dump(2) + "\n");
  const std::string title = html_escape(results["title"].get<std::string>());
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{}</title>\n<style>body "
      "{{font-family: sans-serif; max-width: 960px; margin: auto}} table {{border-collapse: "
      "collapse}} td, th {{border: 1px solid #ccc; padding: 2px 8px; text-align: right}} "
      ".warning {{color: #a60}}</style></head><body>\n<h1>{}</h1>\n",
      title, title);
  html += model_section(results["model"]);
  if (results.contains("reduction")) html += reduction_section(results["reduction"], dir);
  if (results.contains("comparison")) html += comparison_section(results["comparison"], dir);
  if (results.contains("controller")) html += controller_section(results["controller"], dir);
  write_text(dir / "report.html", html + "</body></html>\n");
}

}  // namespace quell::cli
