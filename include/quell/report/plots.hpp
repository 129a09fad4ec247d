// The figures of a study's report (gnuplot SVG, quell/report/gnuplot.hpp): each also writes the
// data it plots as a CSV beside it where the data are series. Every axis label names the quantity
// and its unit.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "quell/identification/stabilization_diagram.hpp"
#include "quell/linalg/types.hpp"
#include "quell/modal/modal_model.hpp"

namespace quell::report {

struct Curve {
  std::string name;
  Vector y;  // on the figure's x; non-finite points are left out of the plot
};

struct Axes {
  std::string x, y;  // labels, with units: "t [s]"
  bool log_x = false, log_y = false;
  std::string style = "lines";  // gnuplot's "with" style
  std::string settings;         // more gnuplot set commands (one per line)
};

// The curves against x, written as a CSV (columns x and the curve names) and plotted as lines.
// Throws FileError as write_csv and run_gnuplot.
void line_figure(const Vector& x, const std::vector<Curve>& curves, const Axes& axes,
                 const std::filesystem::path& csv, const std::filesystem::path& svg);

// One panel of a grid of line plots: its title and curves.
struct Panel {
  std::string title;
  std::vector<Curve> curves;
};

// Small line plots on one x in a grid (gnuplot multiplot, `columns` panels to a row, in order),
// each titled, with the same axes; the first panel's key names the curves, which every panel
// draws in the same order and colours. The CSV has x and every panel's curves ("TITLE: NAME").
// Throws InvalidArgument for no panel or columns < 1, FileError as write_csv and run_gnuplot.
void line_grid_figure(const Vector& x, const std::vector<Panel>& panels, Eigen::Index columns,
                      const Axes& axes, const std::filesystem::path& csv,
                      const std::filesystem::path& svg);

struct HeatMapAxes {
  std::string x, y, value;  // labels, with units
  // true: each point a rectangle reaching half way to the next x and y values of the points (a
  // Cartesian grid, spacing uneven or not); false: a dot at each point (scattered points)
  bool cells = true;
  std::string title;
};

// A heat map of value(i) at (x(i), y(i)), coloured by a palette with its colour box; non-finite
// values are left blank. `mark` circles one point (a sweep's worst). Writes the data as a CSV
// (x, y, the cell's x_low, x_high, y_low, y_high, value). Throws InvalidArgument for vectors of
// different sizes or none, FileError as write_csv and run_gnuplot.
void heat_map_figure(const Vector& x, const Vector& y, const Vector& value, const HeatMapAxes& axes,
                     const std::optional<std::pair<double, double>>& mark,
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

// The stabilization diagram (Peeters & De Roeck 2001, Fig. 3): every pole of every order at its
// frequency, marked stable (frequency, damping and shape), stable in frequency only, or new; the
// selected modes as vertical lines. The poles are written as a CSV (order, frequency_hz,
// damping, stable_frequency, stable) beside the figure.
void stabilization_figure(const StabilizationDiagram& diagram, const std::filesystem::path& csv,
                          const std::filesystem::path& svg);

}  // namespace quell::report
