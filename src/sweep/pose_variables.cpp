// Pose variables of a sweep set into the case's model.pose (the text form of fem::parse_pose,
// "NAME=VALUE,...") and checked on the structure by fem::parse_pose.
#include "quell/sweep/pose_variables.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "quell/base/error.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"

namespace quell::sweep {

bool is_pose_variable(std::string_view path) {
  return !path.empty() && path.find_first_of(".[") == std::string_view::npos;
}

std::string pose_with_values(std::string_view pose, const std::vector<std::string>& names,
                             const std::vector<double>& values) {
  require(names.size() == values.size(), "pose_with_values: {} names but {} values", names.size(),
          values.size());
  std::vector<std::string> items;
  for (std::size_t start = 0; start < pose.size();) {
    const std::size_t comma = std::min(pose.find(',', start), pose.size());
    const std::string_view item = pose.substr(start, comma - start);
    const std::size_t equals = item.find('=');
    require(equals != std::string_view::npos, "model.pose '{}': the entry '{}' has no '='", pose,
            item);
    if (std::find(names.begin(), names.end(), item.substr(0, equals)) == names.end())
      items.emplace_back(item);
    start = comma + 1;
  }
  for (std::size_t k = 0; k < names.size(); ++k)
    items.push_back(fmt::format("{}={}", names[k], values[k]));  // fmt: the shortest exact form
  return fmt::format("{}", fmt::join(items, ","));
}

void check_pose_variables(const study::ModelSpec& model, const std::vector<std::string>& names,
                          std::string_view case_source) {
  if (names.empty()) return;
  const std::string swept = fmt::format("{}", fmt::join(names, ", "));
  try {
    require(study::is_structure(model),
            "{}'s model is {}, not a structure: a pose variable is a joint variable of a "
            "structure (.yaml)",
            case_source, model.source);
    (void)fem::parse_pose(fem::read_structure(model.source), model.pose);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(fmt::format("--over {}: {}", swept, e.what()));
  }
}

}  // namespace quell::sweep
