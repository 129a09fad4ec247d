// The figures of a study's report (docs/results-json.md "figures"): which SVG files the report
// has for a result, with their captions and the section each belongs to, in page order.
#pragma once

#include <string>
#include <vector>

#include "quell/study/study_result.hpp"

namespace quell::report {

// A figure of the report: its SVG file (in the report directory), a caption, and the section of
// the report it belongs to ("model", "identify", "reduction", "comparison", "controller",
// "vibration", "hardware").
struct Figure {
  std::string file, caption, section;
};

// The first mode shapes drawn in the report (or all, when the model has fewer).
inline constexpr Eigen::Index kModeShapes = 6;

// Every figure quell::report::write_report draws for `result`.
std::vector<Figure> figure_list(const study::StudyResult& result);

}  // namespace quell::report
