// The outputs of `quell run`: figures (gnuplot SVG, each also a file in OUT/), results.json and
// a self-contained report.html (figures inlined, no network access needed to view it).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quell/lti/time_series.hpp"
#include "quell/modal/modal_model.hpp"

namespace quell::cli {

// A figure of the report: its SVG file (in the run directory), a caption, and the section of
// the report it belongs to ("model", "reduction", "comparison", "controller", "vibration").
struct Figure {
  std::string file, caption, section;
};
using Figures = std::vector<Figure>;

struct Curve {
  std::string name;
  Vector y;  // on the figure's x; non-finite points are left out of the plot
};

struct Axes {
  std::string x, y;  // labels
  bool log_x = false, log_y = false;
  std::string style = "lines";  // gnuplot's "with" style
  std::string settings;         // more gnuplot set commands (one per line)
};

// The curves against x, written as a CSV (columns x and the curve names) and plotted as lines.
void line_figure(const Vector& x, const std::vector<Curve>& curves, const Axes& axes,
                 const std::filesystem::path& csv, const std::filesystem::path& svg);

// Bar chart of the Hankel singular values (log scale), the first `kept` marked as kept.
void hsv_figure(const Vector& hsv, Eigen::Index kept, const std::filesystem::path& svg);

// Thesis Figs. 3.9–3.16: the diagonals of the observability and controllability Gramians of the
// oscillatory part, unbalanced (modal coordinates, scattered over the states) and balanced (equal
// and sorted: the Hankel singular values), as bars on a log scale, side by side.
void gramian_figure(const Vector& wo_diagonal, const Vector& wc_diagonal,
                    const Vector& balanced_wo_diagonal, const Vector& balanced_wc_diagonal,
                    const std::filesystem::path& svg);

// The first `count` mode shapes at the model's DOFs (the rows of the modal matrix, each scaled
// to a largest entry of 1), one line per mode over the DOFs in table order.
void mode_shape_figure(const ModalModel& modes, Eigen::Index count,
                       const std::filesystem::path& csv, const std::filesystem::path& svg);

// The channel `output` of each response (all on the grid t) against t, written as a CSV with
// columns t and `names`, and plotted.
void response_figure(const Vector& t, const std::vector<TimeSeries>& responses,
                     const std::vector<std::string>& names, const std::string& output,
                     const std::filesystem::path& csv, const std::filesystem::path& svg);

// results.json (with the "figures" list) and report.html in `dir`, from the results of the
// stages; each figure is inlined in its section.
void write_report(nlohmann::json results, const Figures& figures, const std::filesystem::path& dir);

}  // namespace quell::cli
