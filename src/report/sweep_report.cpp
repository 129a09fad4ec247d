// The report of a sweep: per quantity a heat map (two or more swept variables) or a line (one),
// its worst point named; the modal map; results.json (docs/sweep.md "Report").
#include "quell/report/sweep_report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>

#include "quell/io/atomic_file.hpp"
#include "quell/io/json_value.hpp"
#include "quell/report/plots.hpp"
#include "quell/sweep/csv_export.hpp"

namespace quell::report {
namespace {

namespace fs = std::filesystem;
using sweep::PointRecord;
using sweep::SweepQuantity;

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegree = 180.0 / std::numbers::pi;

// The position of the tracked frequencies among the record's arrays (kArrayColumns).
constexpr std::size_t kFrequencies = 0;
constexpr std::size_t kTrackedFrequencies = 2;

// A swept variable as drawn: in degrees when it was given in degrees (its text in the store's
// grid, "q3=0:15:90deg", ends in deg), as stored otherwise.
struct Axis {
  std::string path;
  bool degrees = false;

  double drawn(double stored) const { return degrees ? stored * kDegree : stored; }
  std::string label() const { return degrees ? path + " [deg]" : path; }
  std::string text(double stored) const {
    return degrees ? fmt::format("{} = {:.4g}°", path, drawn(stored))
                   : fmt::format("{} = {:.4g}", path, stored);
  }
};

// Whether `path`'s text in the grid's description (sweep::SweepGrid::description: the texts
// joined by " × ", or listed after "monte carlo …: " joined by ", ") ends in deg.
bool given_in_degrees(std::string_view grid, const std::string& path) {
  const std::string key = path + "=";
  for (std::size_t at = grid.find(key); at != std::string_view::npos; at = grid.find(key, at + 1)) {
    if (at > 0 && grid[at - 1] != ' ') continue;
    const std::string_view text =
        grid.substr(at, std::min(grid.find(" × ", at), grid.find(", ", at)) - at);
    return text.ends_with("deg");
  }
  return false;
}

std::vector<Axis> axes_of(const sweep::StoreIdentity& identity) {
  std::vector<Axis> axes;
  for (const std::string& path : identity.variables)
    axes.push_back({.path = path, .degrees = given_in_degrees(identity.grid, path)});
  return axes;
}

std::string worst_text(const SweepQuantity& q, const sweep::WorstPoint& worst,
                       const std::vector<Axis>& axes) {
  std::vector<std::string> at;
  for (std::size_t j = 0; j < axes.size(); ++j) at.push_back(axes[j].text(worst.swept[j]));
  return fmt::format("worst {} = {:.4g} at {}", q.name, worst.value, fmt::join(at, ", "));
}

bool worse(const SweepQuantity& q, double a, double b) {
  return q.worse == sweep::Worse::higher ? a > b : a < b;
}

// The quantity over the first variable (one variable), as a line through the points in order.
void line_over_one(const SweepQuantity& q, const std::vector<PointRecord>& sorted, const Axis& axis,
                   const sweep::WorstPoint& worst, bool scattered, const fs::path& dir) {
  Vector x(Eigen::Index(sorted.size())), y(x.size());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    x(Eigen::Index(i)) = axis.drawn(sorted[i].swept[0]);
    const std::optional<double> v = q.value(sorted[i]);
    y(Eigen::Index(i)) = v && std::isfinite(*v) ? *v : kNoValue;
  }
  const std::string mark =
      std::isfinite(worst.value)
          ? fmt::format(
                "set label 1 at {:.17g},{:.17g} point pt 6 ps 3 lw 2 lc rgb 'black' "
                "front\n",
                axis.drawn(worst.swept[0]), worst.value)
          : std::string();
  line_figure(x, {{q.name, y}},
              {.x = axis.label(),
               .y = q.label,
               .style = scattered ? "points" : "linespoints",
               .settings = mark},
              dir / (q.name + ".csv"), dir / (q.name + ".svg"));
}

// The quantity over the first two variables, each (x, y) cell the worst over the others.
void heat_map_over_two(const SweepQuantity& q, const std::vector<PointRecord>& records,
                       const std::vector<Axis>& axes, const sweep::WorstPoint& worst,
                       bool scattered, const fs::path& dir) {
  std::map<std::pair<double, double>, double> cells;
  for (const PointRecord& r : records) {
    const std::optional<double> v = q.value(r);
    const auto [at, fresh] = cells.try_emplace({r.swept[0], r.swept[1]}, v ? *v : kNoValue);
    if (!fresh && v && (std::isnan(at->second) || worse(q, *v, at->second))) at->second = *v;
  }
  Vector x(Eigen::Index(cells.size())), y(x.size()), value(x.size());
  Eigen::Index i = 0;
  for (const auto& [xy, v] : cells) {
    x(i) = axes[0].drawn(xy.first);
    y(i) = axes[1].drawn(xy.second);
    value(i++) = v;
  }
  const std::string others =
      axes.size() > 2
          ? fmt::format(", each cell the worst over the other {} variables", axes.size() - 2)
          : std::string();
  heat_map_figure(x, y, value,
                  {.x = axes[0].label(),
                   .y = axes[1].label(),
                   .value = q.label,
                   .cells = !scattered,
                   .title = q.name + others},
                  std::pair{axes[0].drawn(worst.swept[0]), axes[1].drawn(worst.swept[1])},
                  dir / (q.name + ".csv"), dir / (q.name + ".svg"));
}

// The figure of one quantity, or a warning when no point has a value of it.
void quantity_figure(const SweepQuantity& q, const std::vector<PointRecord>& sorted,
                     const std::vector<Axis>& axes, bool scattered, const fs::path& dir,
                     SweepReport& report) {
  const std::optional<sweep::WorstPoint> worst = sweep::worst_point(sorted, q);
  if (!worst) {
    report.warnings.push_back(
        fmt::format("{}: no point has a value (the case does not compute it): no figure", q.name));
    return;
  }
  if (axes.size() == 1)
    line_over_one(q, sorted, axes[0], *worst, scattered, dir);
  else
    heat_map_over_two(q, sorted, axes, *worst, scattered, dir);
  const std::string text = worst_text(q, *worst, axes);
  report.figures.push_back(
      {.file = q.name + ".svg",
       .quantity = q.name,
       .caption =
           fmt::format("{} over {}{}; {}", q.label,
                       axes.size() == 1 ? axes[0].path : axes[0].path + " × " + axes[1].path,
                       axes.size() > 2 ? " (each cell the worst over the others)" : "", text),
       .worst = worst,
       .worst_text = text});
}

// The variable of the modal map: the first pose variable (a path without '.' or '['), else the
// first variable.
std::size_t modal_map_variable(const std::vector<Axis>& axes) {
  for (std::size_t j = 0; j < axes.size(); ++j)
    if (axes[j].path.find_first_of(".[") == std::string::npos) return j;
  return 0;
}

// The points of the modal map: on a Cartesian grid those where every other variable has the
// value of the grid's first stored point, all of them when scattered; by the map's variable.
std::vector<PointRecord> modal_map_points(std::vector<PointRecord> records, std::size_t variable,
                                          bool scattered) {
  if (!scattered) {
    const auto first = std::min_element(
        records.begin(), records.end(),
        [](const PointRecord& a, const PointRecord& b) { return a.point < b.point; });
    const std::vector<double> base = first->swept;
    std::erase_if(records, [&](const PointRecord& r) {
      for (std::size_t j = 0; j < base.size(); ++j)
        if (j != variable && r.swept[j] != base[j]) return true;
      return false;
    });
  }
  std::stable_sort(records.begin(), records.end(),
                   [variable](const PointRecord& a, const PointRecord& b) {
                     return a.swept[variable] < b.swept[variable];
                   });
  return records;
}

// "1st", "2nd", "3rd", "4th", …, "11th", "12th", "13th", "21st", …
std::string ordinal(std::size_t n) {
  const std::size_t last = n % 10, tens = n % 100;
  const char* suffix = tens >= 11 && tens <= 13 ? "th"
                       : last == 1              ? "st"
                       : last == 2              ? "nd"
                       : last == 3              ? "rd"
                                                : "th";
  return fmt::format("{}{}", n, suffix);
}

// The name of tracked mode m in the map: "mode 3 (1st vertical)" by its kind at the map's first
// point that has kinds (the 1st, 2nd … of that kind there), "mode 3" without kinds.
std::string mode_name(const std::vector<PointRecord>& points, std::size_t m) {
  const auto with_kinds = std::find_if(points.begin(), points.end(), [m](const PointRecord& r) {
    return r.tracked_kinds.size() > m;
  });
  if (with_kinds == points.end()) return fmt::format("mode {}", m + 1);
  const std::vector<std::string>& kinds = with_kinds->tracked_kinds;
  const auto count = std::count(kinds.begin(), kinds.begin() + std::ptrdiff_t(m) + 1, kinds[m]);
  return fmt::format("mode {} ({} {})", m + 1, ordinal(std::size_t(count)), kinds[m]);
}

void modal_map(const std::vector<PointRecord>& records, const std::vector<Axis>& axes,
               bool scattered, const fs::path& dir, SweepReport& report) {
  const std::size_t variable = modal_map_variable(axes);
  const std::vector<PointRecord> points = modal_map_points(records, variable, scattered);
  const bool tracked = std::any_of(points.begin(), points.end(), [](const PointRecord& r) {
    return !r.arrays[kTrackedFrequencies].empty();
  });
  const std::size_t array = tracked ? kTrackedFrequencies : kFrequencies;
  std::size_t modes = 0;
  for (const PointRecord& r : points) modes = std::max(modes, r.arrays[array].size());
  if (modes == 0) {
    report.warnings.push_back("modal_map: no point has modal frequencies: no figure");
    return;
  }
  const Axis& axis = axes[variable];
  Vector x(Eigen::Index(points.size()));
  std::vector<Curve> curves;
  for (std::size_t m = 0; m < modes; ++m)
    curves.push_back({tracked ? mode_name(points, m) : fmt::format("mode {}", m + 1),
                      Vector::Constant(x.size(), kNoValue)});
  for (std::size_t i = 0; i < points.size(); ++i) {
    x(Eigen::Index(i)) = axis.drawn(points[i].swept[variable]);
    const std::vector<double>& f = points[i].arrays[array];
    for (std::size_t m = 0; m < f.size(); ++m) curves[m].y(Eigen::Index(i)) = f[m];
  }
  line_figure(x, curves,
              {.x = axis.label(),
               .y = "frequency [Hz]",
               .log_y = true,
               .style = scattered ? "points" : "linespoints",
               .settings = "set key outside right\n"},
              dir / "modal_map.csv", dir / "modal_map.svg");
  const std::string others = scattered || axes.size() == 1
                                 ? std::string()
                                 : " (the other variables at the grid's first point)";
  report.figures.push_back(
      {.file = "modal_map.svg",
       .quantity = "modal_map",
       .caption = tracked ? fmt::format("the modes tracked by MAC from the grid's first point "
                                        "against {}{}: mode j is the same shape throughout, named "
                                        "by its kind at the first point",
                                        axis.path, others)
                          : fmt::format("the modal frequencies in ascending order against {}{} "
                                        "(not tracked: no pose variable)",
                                        axis.path, others)});
}

nlohmann::json worst_json(const SweepFigure& f, const std::vector<Axis>& axes) {
  if (!f.worst) return nullptr;
  nlohmann::json at = nlohmann::json::object();
  for (std::size_t j = 0; j < axes.size(); ++j) at[axes[j].path] = json_number(f.worst->swept[j]);
  return {{"point", f.worst->point},
          {"value", json_number(f.worst->value)},
          {"at", at},
          {"text", f.worst_text}};
}

nlohmann::json results_json(const sweep::StoreIdentity& identity,
                            const std::vector<PointRecord>& records, const SweepReport& report,
                            const std::vector<Axis>& axes) {
  nlohmann::json variables = nlohmann::json::array();
  for (const Axis& a : axes) variables.push_back({{"path", a.path}, {"degrees", a.degrees}});
  nlohmann::json figures = nlohmann::json::array();
  for (const SweepFigure& f : report.figures)
    figures.push_back({{"file", f.file},
                       {"quantity", f.quantity},
                       {"caption", f.caption},
                       {"worst", worst_json(f, axes)}});
  return {{"case_file", identity.case_file},
          {"grid", identity.grid},
          {"variables", variables},
          {"points", identity.points},
          {"stored", records.size()},
          {"failed", std::count_if(records.begin(), records.end(),
                                   [](const PointRecord& r) { return !r.error.empty(); })},
          {"figures", figures},
          {"warnings", report.warnings}};
}

}  // namespace

SweepReport write_sweep_report(const sweep::StoreIdentity& identity,
                               const std::vector<PointRecord>& records,
                               const SweepReportOptions& options, const fs::path& dir) {
  std::vector<SweepQuantity> quantities;
  for (const std::string& name : options.quantities.empty()
                                     ? sweep::default_report_quantities(options.quantity)
                                     : options.quantities)
    quantities.push_back(sweep::sweep_quantity(name, options.quantity));
  const std::vector<Axis> axes = axes_of(identity);
  const bool scattered = identity.grid.starts_with("monte carlo");
  std::vector<PointRecord> sorted = records;
  std::sort(sorted.begin(), sorted.end(), sweep::exported_before);
  SweepReport report;
  if (sorted.empty()) {
    report.warnings.push_back("the store holds no point yet: no figure");
  } else {
    for (const SweepQuantity& q : quantities)
      quantity_figure(q, sorted, axes, scattered, dir, report);
    modal_map(sorted, axes, scattered, dir, report);
  }
  write_text_atomically(dir / "results.json",
                        results_json(identity, records, report, axes).dump(2) + "\n");
  return report;
}

}  // namespace quell::report
