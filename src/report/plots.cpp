// The figures of a study's report, drawn by gnuplot as SVG from CSV files of their data (the
// thesis's Figs. 3.8–3.16 and chapter 4's loop figures): line plots, Hankel singular values and
// Gramian diagonals as bars, mode shapes.
#include "quell/report/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "quell/base/error.hpp"
#include "quell/io/csv.hpp"
#include "quell/report/gnuplot.hpp"

namespace quell::report {
namespace {

namespace fs = std::filesystem;

// Text inside a gnuplot single-quoted string (a quote is doubled).
std::string gnuplot_text(const std::string& text) {
  std::string quoted;
  for (const char ch : text) quoted += ch == '\'' ? std::string("''") : std::string(1, ch);
  return quoted;
}

// The extent of each value's cell along one axis: half way to the nearest distinct values below
// and above (as far on the open side of the first and last; ±0.5 for a single value).
std::pair<Vector, Vector> cell_bounds(const Vector& v) {
  const std::set<double> distinct(v.begin(), v.end());
  const std::vector<double> sorted(distinct.begin(), distinct.end());
  Vector low(v.size()), high(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const auto at =
        std::size_t(std::lower_bound(sorted.begin(), sorted.end(), v(i)) - sorted.begin());
    const double below = at > 0 ? (sorted[at] - sorted[at - 1]) / 2 : -1.0;
    const double above = at + 1 < sorted.size() ? (sorted[at + 1] - sorted[at]) / 2 : -1.0;
    const double single = sorted.size() == 1 ? 0.5 : std::max(below, above);
    low(i) = v(i) - (below > 0 ? below : single);
    high(i) = v(i) + (above > 0 ? above : single);
  }
  return {low, high};
}

}  // namespace

void heat_map_figure(const Vector& x, const Vector& y, const Vector& value, const HeatMapAxes& axes,
                     const std::optional<std::pair<double, double>>& mark, const fs::path& csv,
                     const fs::path& svg) {
  require(x.size() > 0 && x.size() == y.size() && x.size() == value.size(),
          "heat_map_figure: {} x, {} y and {} values (expected the same number, > 0)", x.size(),
          y.size(), value.size());
  const auto [x_low, x_high] = cell_bounds(x);
  const auto [y_low, y_high] = cell_bounds(y);
  Matrix columns(x.size(), 7);
  columns << x, y, x_low, x_high, y_low, y_high, value.unaryExpr([](double v) {
    return std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
  });
  write_csv(csv, {axes.x, axes.y, "x_low", "x_high", "y_low", "y_high", axes.value}, columns);
  const std::string data = gnuplot_text(csv.string());
  const std::string plot = axes.cells
                               ? fmt::format(
                                     "plot '{}' every ::1 using 1:2:3:4:5:6:7 with boxxyerror fc "
                                     "palette notitle\n",
                                     data)
                               : fmt::format(
                                     "plot '{}' every ::1 using 1:2:7 with points pt 7 ps 1.5 lc "
                                     "palette notitle\n",
                                     data);
  const std::string marked =
      mark ? fmt::format(
                 "set label 1 at {:.17g},{:.17g} point pt 6 ps 3 lw 2 lc rgb 'black' "
                 "front\n",
                 mark->first, mark->second)
           : std::string();
  run_gnuplot(svg_terminal() + fmt::format("set output '{}'\n", gnuplot_text(svg.string())) +
              "set datafile separator ','\nset datafile missing 'nan'\nset palette rgbformulae "
              "33,13,10\nset style fill solid 1.0 noborder\nset grid front\n" +
              fmt::format("set xlabel '{}' noenhanced\nset ylabel '{}' noenhanced\nset cblabel "
                          "'{}' noenhanced\nset title '{}' noenhanced\n",
                          gnuplot_text(axes.x), gnuplot_text(axes.y), gnuplot_text(axes.value),
                          gnuplot_text(axes.title)) +
              marked + plot);
}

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

void line_grid_figure(const Vector& x, const std::vector<Panel>& panels, Eigen::Index columns,
                      const Axes& axes, const fs::path& csv, const fs::path& svg) {
  require(!panels.empty() && columns >= 1,
          "line_grid_figure: expected panels (got {}) and columns >= 1 (got {})", panels.size(),
          columns);
  const Eigen::Index rows = (Eigen::Index(panels.size()) + columns - 1) / columns;
  std::vector<std::string> header{axes.x};
  std::vector<const Vector*> series;
  for (const Panel& panel : panels)
    for (const Curve& curve : panel.curves) {
      header.push_back(panel.title + ": " + curve.name);
      series.push_back(&curve.y);
    }
  Matrix data(x.size(), Eigen::Index(series.size()) + 1);
  data.col(0) = x;
  for (std::size_t k = 0; k < series.size(); ++k) data.col(Eigen::Index(k) + 1) = *series[k];
  write_csv(csv, header, data);
  std::string script =
      svg_terminal(int(std::max<Eigen::Index>(900, 400 * columns)),
                   int(std::max<Eigen::Index>(500, 320 * rows))) +
      fmt::format("set output '{}'\n", gnuplot_text(svg.string())) +
      "set datafile separator ','\nset datafile missing 'nan'\nset grid\n" + axes.settings +
      fmt::format("set xlabel '{}' noenhanced\nset ylabel '{}' noenhanced\n", gnuplot_text(axes.x),
                  gnuplot_text(axes.y)) +
      (axes.log_x ? "set logscale x\n" : "") + (axes.log_y ? "set logscale y\n" : "") +
      fmt::format("set multiplot layout {},{}\n", rows, columns);
  std::size_t column = 2;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    script += fmt::format("set title '{}' noenhanced\n{}plot ", gnuplot_text(panels[p].title),
                          p == 0 ? "set key top right noenhanced font ',9'\n" : "unset key\n");
    for (std::size_t k = 0; k < panels[p].curves.size(); ++k, ++column)
      script += fmt::format("{}'{}' every ::1 using 1:{} with {} lw {} title '{}'", k ? ", " : "",
                            gnuplot_text(csv.string()), column, axes.style, k == 0 ? 2.0 : 1.2,
                            gnuplot_text(panels[p].curves[k].name));
    script += "\n";
  }
  run_gnuplot(script + "unset multiplot\n");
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

void stabilization_figure(const StabilizationDiagram& diagram, const fs::path& csv,
                          const fs::path& svg) {
  Eigen::Index poles = 0;
  for (const StabilizationOrder& order : diagram.orders) poles += Eigen::Index(order.poles.size());
  Matrix rows(poles, 5);
  Eigen::Index k = 0;
  for (const StabilizationOrder& order : diagram.orders)
    for (const StabilizationPole& pole : order.poles)
      rows.row(k++) << double(order.order), pole.mode.frequency_hz, pole.mode.damping,
          double(pole.stable_frequency), double(pole.stable());
  write_csv(csv, {"order", "frequency_hz", "damping", "stable_frequency", "stable"}, rows);
  std::string arrows;
  for (const SelectedMode& mode : diagram.selected)
    arrows += fmt::format(
        "set arrow from {0:.17g}, graph 0 to {0:.17g}, graph 1 nohead lc rgb "
        "'#999999' dt 2\n",
        mode.mode.frequency_hz);
  // The orders' range always, and a frequency range when no order has a pole (a diagram of
  // real poles only), which gnuplot cannot take from data it does not have.
  const Eigen::Index last = diagram.orders.empty() ? 1 : diagram.orders.back().order;
  const std::string ranges =
      fmt::format("set yrange [0:{}]\n{}", last + 1, poles == 0 ? "set xrange [0:1]\n" : "");
  const std::string file = gnuplot_text(csv.string());
  run_gnuplot(
      svg_terminal() + fmt::format("set output '{}'\n", gnuplot_text(svg.string())) +
      "set datafile separator ','\nset key outside bottom center horizontal\nset grid\n"
      "set xlabel 'frequency [Hz]'\nset ylabel 'model order'\n" +
      ranges + arrows +
      fmt::format("plot '{0}' every ::1 using 2:($5 > 0 ? $1 : 1/0) with points pt 7 ps 0.8 lc "
                  "rgb '#1f77b4' title 'stable (frequency, damping, shape)', '{0}' every ::1 "
                  "using 2:($5 == 0 && $4 > 0 ? $1 : 1/0) with points pt 1 lc rgb '#ff7f0e' "
                  "title 'stable frequency', '{0}' every ::1 using 2:($4 == 0 ? $1 : 1/0) with "
                  "points pt 6 ps 0.5 lc rgb '#999999' title 'new or unstable'\n",
                  file));
}

}  // namespace quell::report
