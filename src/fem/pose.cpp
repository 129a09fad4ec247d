// Poses of a structure's joint variables (the joint space of Siciliano et al., "Robotics:
// Modelling, Planning and Control", §2.8): parsing "q2=30deg,q4=0.25" and the range checks.
#include "quell/fem/pose.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"
#include "quell/yaml/nearest_name.hpp"

namespace quell::fem {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// A value this close to an end of its range (relative to the range's scale) is inside: a range
// written in degrees and a value in radians differ in the last bits.
constexpr double kRangeTolerance = 1e-12;

int variable_index(const Structure& s, std::string_view name) {
  for (std::size_t i = 0; i < s.joint_variables.size(); ++i)
    if (s.joint_variables[i].name == name) return int(i);
  return -1;
}

[[noreturn]] void unknown_variable(const Structure& s, std::string_view name) {
  std::vector<std::string> names;
  for (const JointVariable& v : s.joint_variables) names.push_back(v.name);
  if (names.empty())
    throw InvalidArgument(
        fmt::format("pose: unknown joint '{}': {} has no joint variables", name, s.file));
  throw InvalidArgument(fmt::format("pose: unknown joint '{}'{} (the joints are {})", name,
                                    suggestion(name, names), fmt::join(names, ", ")));
}

}  // namespace

double parse_joint_value(std::string_view text, JointVariableType type, std::string_view what) {
  const bool degrees = text.ends_with("deg");
  const std::string_view digits = degrees ? text.substr(0, text.size() - 3) : text;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  require(!digits.empty() && ec == std::errc() && end == digits.data() + digits.size() &&
              std::isfinite(value),
          "{}: expected {}, found '{}'", what,
          type == JointVariableType::revolute ? "an angle in radians or with 'deg' (e.g. 30deg)"
                                              : "an extension in metres (e.g. 0.25)",
          text);
  require(!degrees || type == JointVariableType::revolute,
          "{}: a prismatic joint's extension is in metres, found '{}'", what, text);
  return degrees ? value * kDegree : value;
}

std::string format_joint_value(JointVariableType type, double value) {
  return type == JointVariableType::revolute ? fmt::format("{:.10g} deg", value / kDegree)
                                             : fmt::format("{:.10g} m", value);
}

void check_pose(const Structure& structure, const Pose& pose) {
  for (const auto& [name, value] : pose.values) {
    const int i = variable_index(structure, name);
    if (i < 0) unknown_variable(structure, name);
    const JointVariable& v = structure.joint_variables[std::size_t(i)];
    const double slack = kRangeTolerance * std::max({1.0, std::abs(v.lower), std::abs(v.upper)});
    require(std::isfinite(value) && value >= v.lower - slack && value <= v.upper + slack,
            "pose: {} = {} is outside its range [{}, {}]", name, format_joint_value(v.type, value),
            format_joint_value(v.type, v.lower), format_joint_value(v.type, v.upper));
  }
}

double pose_value(const Structure& structure, const Pose& pose, int variable) {
  const JointVariable& v = structure.joint_variables[std::size_t(variable)];
  const auto it = pose.values.find(v.name);
  return it == pose.values.end() ? v.value : it->second;
}

std::string format_pose(const Structure& structure, const Pose& pose) {
  std::string text;
  for (const auto& [name, value] : pose.values) {
    const int i = variable_index(structure, name);
    if (i < 0) unknown_variable(structure, name);
    text += fmt::format("{}{}={}", text.empty() ? "" : ",", name,
                        format_joint_value(structure.joint_variables[std::size_t(i)].type, value));
  }
  return text.empty() ? "the structure's own pose" : text;
}

std::vector<Pose> parse_pose_sweep(const Structure& structure, std::string_view text,
                                   const Pose& base) {
  require(is_valid_utf8(text), "poses: '{}' is not UTF-8 text", valid_utf8(text));
  const std::size_t equals = text.find('=');
  const std::string_view range = equals == std::string_view::npos ? "" : text.substr(equals + 1);
  const std::size_t first = range.find(':'), second = range.rfind(':');
  require(equals != std::string_view::npos && equals > 0 && first != std::string_view::npos &&
              second != first,
          "poses: expected NAME=START:STEP:STOP (e.g. q3=0:15:90deg), found '{}'", text);
  const std::string_view name = text.substr(0, equals);
  const int i = variable_index(structure, name);
  if (i < 0) unknown_variable(structure, name);
  const JointVariable& v = structure.joint_variables[std::size_t(i)];
  std::string parts[3] = {std::string(range.substr(0, first)),
                          std::string(range.substr(first + 1, second - first - 1)),
                          std::string(range.substr(second + 1))};
  if (parts[2].ends_with("deg") && !parts[0].ends_with("deg") && !parts[1].ends_with("deg")) {
    parts[0] += "deg";
    parts[1] += "deg";
  }
  const std::string what = fmt::format("poses: {}", name);
  const double start = parse_joint_value(parts[0], v.type, what);
  const double step = parse_joint_value(parts[1], v.type, what);
  const double stop = parse_joint_value(parts[2], v.type, what);
  require(step > 0.0 && stop >= start,
          "{}: expected STEP > 0 and STOP >= START, found '{}' (start {}, step {}, stop {})", what,
          text, format_joint_value(v.type, start), format_joint_value(v.type, step),
          format_joint_value(v.type, stop));
  constexpr double kStepTolerance = 1e-9;  // STOP reached by the steps to rounding
  constexpr double kMaxPoses = 10000;
  const double steps = std::floor((stop - start) / step + kStepTolerance);
  require(steps < kMaxPoses, "{}: {} poses, at most {}", what, steps + 1, kMaxPoses);
  std::vector<Pose> poses;
  for (int k = 0; k <= int(steps); ++k) {
    Pose pose = base;
    pose.values[std::string(name)] = start + k * step;
    check_pose(structure, pose);
    poses.push_back(std::move(pose));
  }
  return poses;
}

Pose parse_pose(const Structure& structure, std::string_view text) {
  require(is_valid_utf8(text), "pose: '{}' is not UTF-8 text", valid_utf8(text));
  Pose pose;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view item = text.substr(start, comma - start);
    start = comma + 1;
    const std::size_t equals = item.find('=');
    require(equals != std::string_view::npos && equals > 0,
            "pose: expected NAME=VALUE (e.g. q2=30deg,q4=0.25), found '{}'", item);
    const std::string_view name = item.substr(0, equals);
    const int i = variable_index(structure, name);
    if (i < 0) unknown_variable(structure, name);
    const JointVariable& v = structure.joint_variables[std::size_t(i)];
    const double value =
        parse_joint_value(item.substr(equals + 1), v.type, fmt::format("pose: {}", name));
    require(pose.values.emplace(name, value).second, "pose: joint '{}' is given twice", name);
  }
  check_pose(structure, pose);
  return pose;
}

}  // namespace quell::fem
