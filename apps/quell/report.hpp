// The outputs of `quell run`: figures (gnuplot SVG), results.json and a self-contained
// report.html (figures inlined, no network access needed to view it).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quell/lti/time_series.hpp"

namespace quell::cli {

// Bar chart of the Hankel singular values (log scale), the first `kept` marked as kept.
void hsv_figure(const Vector& hsv, Eigen::Index kept, const std::filesystem::path& svg);

// The channel `output` of each response (all on the grid t) against t, written as a CSV with
// columns t and `names`, and plotted.
void response_figure(const Vector& t, const std::vector<TimeSeries>& responses,
                     const std::vector<std::string>& names, const std::string& output,
                     const std::filesystem::path& csv, const std::filesystem::path& svg);

// results.json and report.html in `dir`, from the results of the stages (the figures written by
// the two functions above are inlined when present).
void write_report(const nlohmann::json& results, const std::filesystem::path& dir);

}  // namespace quell::cli
