// The report of a sweep (docs/sweep.md "Report", `quell sweep report`): from a result store's
// records, into a directory, one figure per quantity (quell/sweep/sweep_quantity.hpp) — a heat
// map over the first two swept variables (each cell the worst over the others), a line over the
// one variable of a one-variable sweep — with its worst point circled and named, the modal map
// (the tracked frequencies against the first pose variable), and results.json listing them
// (docs/sweep.md). A figure that has no data (a quantity the case does not compute) is a warning,
// not a failure. Nothing is computed here but the worst points.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "quell/sweep/point_record.hpp"
#include "quell/sweep/result_store.hpp"
#include "quell/sweep/sweep_quantity.hpp"
#include "quell/sweep/worst_point.hpp"

namespace quell::report {

struct SweepReportOptions {
  std::vector<std::string> quantities;  // empty: sweep::default_report_quantities
  sweep::SweepQuantityOptions quantity;
};

struct SweepFigure {
  std::string file;      // the SVG in the report directory (its data in the .csv of that name)
  std::string quantity;  // the quantity drawn, "modal_map" for the modal map
  std::string caption;
  std::optional<sweep::WorstPoint> worst;  // none for the modal map
  std::string worst_text;                  // "worst rms_closed = 0.0012 at q3 = 60°, q4 = 0.3"
};

struct SweepReport {
  std::vector<SweepFigure> figures;
  std::vector<std::string> warnings;  // each figure that could not be drawn, and why
};

// Writes the figures (NAME.svg, NAME.csv) and results.json into `dir` (an existing directory;
// files of the same names are replaced). `identity` is the store's (its grid says which
// variables were given in degrees: they are drawn and named in degrees). Throws InvalidArgument
// as sweep::sweep_quantity for an unknown quantity (before anything is written), FileError for a
// file that cannot be written and when gnuplot is missing or fails.
SweepReport write_sweep_report(const sweep::StoreIdentity& identity,
                               const std::vector<sweep::PointRecord>& records,
                               const SweepReportOptions& options, const std::filesystem::path& dir);

}  // namespace quell::report
