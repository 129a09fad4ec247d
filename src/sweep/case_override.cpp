// Overrides of case-file fields in the YAML text (docs/sweep.md): the scalar's place is yaml-cpp's
// mark of the node (YAML 1.2 §6.3: a plain scalar starts where its mark is and is its text), so
// the replacement touches those bytes only and every other line and column stays as in the file.
#include "quell/sweep/case_override.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/yaml/nearest_name.hpp"
#include "quell/yaml/yaml_reader.hpp"

namespace quell::sweep {
namespace {

// One step of a dotted path: a map key, or a list index (key empty).
struct PathStep {
  std::string key;
  std::size_t index = 0;
};

std::vector<PathStep> path_steps(const std::string& path) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      // No ']' is checked before the pointer past the index is formed (data() + npos overflows:
      // UndefinedBehaviorSanitizer, fuzz/regressions/sweep_variable).
      const std::size_t close = path.find(']', i);
      std::size_t index = 0;
      const bool closed = close != std::string::npos && close > i + 1;
      const auto [end, ec] = closed
                                 ? std::from_chars(path.data() + i + 1, path.data() + close, index)
                                 : std::from_chars_result{path.data(), std::errc::invalid_argument};
      require(closed && ec == std::errc() && end == path.data() + close,
              "--over {}: a list index is [N], N a whole number from 0", path);
      steps.push_back({.index = index});
      i = close + 1;
      if (i < path.size() && path[i] == '.') ++i;
      continue;
    }
    const std::size_t end = std::min(path.find_first_of(".[", i), path.size());
    require(end > i, "--over {}: an empty name in the path", path);
    steps.push_back({.key = path.substr(i, end - i)});
    i = end < path.size() && path[end] == '.' ? end + 1 : end;
  }
  require(!steps.empty() && !steps.front().key.empty(), "--over {}: expected a dotted path", path);
  return steps;
}

bool is_number(std::string_view text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size() &&
         std::isfinite(value);
}

// A plain (unquoted, untagged) scalar: yaml-cpp gives it the non-specific tag "?".
bool is_numeric_scalar(const YAML::Node& n) {
  return n.IsScalar() && n.Tag() == "?" && is_number(n.Scalar());
}

void collect_numeric(const YAML::Node& n, const std::string& prefix,
                     std::vector<std::string>& paths) {
  if (n.IsMap()) {
    for (const auto& entry : n) {
      const std::string key = entry.first.Scalar();
      collect_numeric(entry.second, prefix.empty() ? key : prefix + "." + key, paths);
    }
  } else if (n.IsSequence()) {
    for (std::size_t k = 0; k < n.size(); ++k)
      collect_numeric(n[k], fmt::format("{}[{}]", prefix, k), paths);
  } else if (is_numeric_scalar(n)) {
    paths.push_back(prefix);
  }
}

// The node at `path` (a numeric plain scalar), or InvalidArgument saying why not.
YAML::Node numeric_node(const YAML::Node& root, std::string_view source, const std::string& path) {
  YAML::Node n = root;
  for (const PathStep& step : path_steps(path)) {
    const YAML::Node& parent = n;
    if (!step.key.empty()) {
      const YAML::Node child = parent.IsMap() ? parent[step.key] : YAML::Node();
      if (!child.IsDefined()) {
        std::vector<std::string> fields;
        collect_numeric(root, "", fields);
        throw InvalidArgument(fmt::format("--over {}: {} has no field {}{}", path, source, path,
                                          suggestion(path, fields)));
      }
      n.reset(child);
    } else {
      require(parent.IsSequence() && step.index < parent.size(),
              "--over {}: {} has no entry [{}] there ({})", path, source, step.index,
              parent.IsSequence() ? fmt::format("the list has {}", parent.size())
                                  : std::string("not a list"));
      n.reset(parent[step.index]);
    }
  }
  require(!n.IsMap() && !n.IsSequence(), "--over {}: in {} this is a {}, not a number", path,
          source, n.IsMap() ? "map" : "list");
  require(is_numeric_scalar(n), "--over {}: in {} this is '{}', not a number", path, source,
          n.IsScalar() ? n.Scalar() : std::string());
  return n;
}

std::string shortest(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace

std::vector<std::string> numeric_fields(std::string_view text, std::string_view source) {
  const YamlReader reader{std::string(source)};
  std::vector<std::string> paths;
  collect_numeric(parse_yaml(text, reader), "", paths);
  return paths;
}

std::string override_fields(std::string_view text, std::string_view source,
                            const std::vector<std::string>& paths,
                            const std::vector<double>& values) {
  require(paths.size() == values.size(), "override_fields: {} paths but {} values", paths.size(),
          values.size());
  const YamlReader reader{std::string(source)};
  const YAML::Node root = parse_yaml(text, reader);
  struct Replacement {
    std::size_t position, length;
    std::string value;
  };
  std::vector<Replacement> replacements;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const YAML::Node n = numeric_node(root, source, paths[k]);
    replacements.push_back({std::size_t(n.Mark().pos), n.Scalar().size(), shortest(values[k])});
  }
  std::sort(replacements.begin(), replacements.end(),
            [](const Replacement& a, const Replacement& b) { return a.position > b.position; });
  std::string result(text);
  for (const Replacement& r : replacements) result.replace(r.position, r.length, r.value);
  return result;
}

}  // namespace quell::sweep
