// Plant specs: the input and output signals of a structural plant as text (the grammar of
// plant_spec.hpp), parsed from the right so that DOF addresses may contain ':' themselves.
#include "quell/modal/plant_spec.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <optional>

#include "quell/base/error.hpp"
#include "quell/base/text.hpp"

namespace quell {
namespace {

using text::trimmed;

constexpr std::array<std::string_view, 3> kBaseDirections = {"ux", "uy", "uz"};
constexpr std::array<std::string_view, 2> kRoles = {"control", "disturbance"};
constexpr std::array<std::string_view, 3> kQuantities = {"disp", "vel", "acc"};
constexpr std::array<std::string_view, 4> kFrames = {"abs", "absolute", "rel", "relative"};

template <std::size_t N>
bool is_one_of(std::string_view word, const std::array<std::string_view, N>& words) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

// "NAME=REST" → {NAME, REST}; no '=' → {nullopt, text}. Both parts trimmed.
std::pair<std::optional<std::string>, std::string_view> split_name(std::string_view text,
                                                                   std::string_view kind) {
  const auto equals = text.find('=');
  if (equals == std::string_view::npos) return {std::nullopt, trimmed(text)};
  const std::string_view name = trimmed(text.substr(0, equals));
  require(!name.empty(), "{} '{}': expected a NAME before '=', got an empty name", kind, text);
  return {std::string(name), trimmed(text.substr(equals + 1))};
}

// Removes a trailing ":WORD" from `rest` when WORD is one of `words`; returns WORD.
template <std::size_t N>
std::optional<std::string_view> take_suffix(std::string_view& rest,
                                            const std::array<std::string_view, N>& words) {
  const auto colon = rest.rfind(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const std::string_view word = trimmed(rest.substr(colon + 1));
  if (!is_one_of(word, words)) return std::nullopt;
  rest = trimmed(rest.substr(0, colon));
  return word;
}

// A DOF address: non-empty, and none of its ':' parts after the point (which may be named
// anything) a keyword in the wrong place.
std::string checked_dof(std::string_view dof, std::string_view kind, std::string_view text,
                        std::string_view expected) {
  require(!dof.empty(), "{} '{}': expected a DOF address, got an empty one", kind, text);
  const std::vector<std::string_view> parts = text::split(dof, ':');
  for (auto it = parts.begin() + 1; it < parts.end(); ++it) {
    const auto part = *it;
    const std::string_view word = trimmed(part);
    require(!is_one_of(word, kRoles) && !is_one_of(word, kQuantities) && !is_one_of(word, kFrames),
            "{} '{}': expected {}, got '{}' inside the DOF address '{}'", kind, text, expected,
            word, dof);
  }
  return std::string(dof);
}

// "F(ARG)" → ARG when `target` starts with "F(" ; nullopt otherwise.
std::optional<std::string_view> call_argument(std::string_view target, std::string_view function,
                                              std::string_view text) {
  if (!target.starts_with(function) || !trimmed(target.substr(function.size())).starts_with('('))
    return std::nullopt;
  const std::string_view call = trimmed(target.substr(function.size()));
  require(call.back() == ')', "input '{}': expected '{}(...)' to end with ')', got '{}'", text,
          function, call);
  return trimmed(call.substr(1, call.size() - 2));
}

InputRole role_of(std::string_view word) {
  return word == "disturbance" ? InputRole::disturbance : InputRole::control;
}

// The target without its name and role: a DOF, torque(DOF, DOF) or base(DIRECTION).
void parse_target(InputSpec& spec, std::string_view target, std::string_view text) {
  constexpr std::string_view kExpected = "DOF, torque(DOF,DOF) or base(ux|uy|uz) [:ROLE]";
  if (const auto pair = call_argument(target, "torque", text)) {
    const auto comma = pair->find(',');
    require(comma != std::string_view::npos && pair->find(',', comma + 1) == std::string_view::npos,
            "input '{}': expected torque(DOF,DOF) with two DOFs, got 'torque({})'", text, *pair);
    spec.kind = InputKind::torque_pair;
    spec.dofs = {checked_dof(trimmed(pair->substr(0, comma)), "input", text, kExpected),
                 checked_dof(trimmed(pair->substr(comma + 1)), "input", text, kExpected)};
  } else if (const auto direction = call_argument(target, "base", text)) {
    require(is_one_of(*direction, kBaseDirections),
            "input '{}': expected base(ux), base(uy) or base(uz), got 'base({})'", text,
            *direction);
    spec.kind = InputKind::base_acceleration;
    spec.dofs = {std::string(*direction)};
  } else {
    spec.kind = InputKind::force;
    spec.dofs = {checked_dof(target, "input", text, kExpected)};
  }
}

constexpr std::string_view quantity_word(OutputQuantity q) {
  return q == OutputQuantity::displacement ? "disp" : q == OutputQuantity::velocity ? "vel" : "acc";
}

// The DOFs of a (possibly hand-made) spec agree with its kind.
void check_target(const InputSpec& spec) {
  const std::size_t expected = spec.kind == InputKind::torque_pair ? 2 : 1;
  require(spec.dofs.size() == expected && !spec.name.empty(),
          "input '{}': expected a name and {} DOF(s), got {} DOF(s)", to_string(spec), expected,
          spec.dofs.size());
  require(spec.kind != InputKind::torque_pair || spec.dofs[0] != spec.dofs[1],
          "input '{}': expected a torque pair between two different DOFs, got {} twice",
          to_string(spec), spec.dofs[0]);
  require(spec.kind != InputKind::base_acceleration || is_one_of(spec.dofs[0], kBaseDirections),
          "input '{}': expected a base direction ux, uy or uz, got '{}'", to_string(spec),
          spec.dofs[0]);
}

}  // namespace

InputSpec parse_input_spec(std::string_view text) {
  auto [name, rest] = split_name(text, "input");
  InputSpec spec;
  if (const auto role = take_suffix(rest, kRoles)) spec.role = role_of(*role);
  require(!rest.empty(), "input '{}': expected a target (DOF, torque(...) or base(...)), got none",
          text);
  parse_target(spec, rest, text);
  spec.name = name ? *name : std::string(rest);
  return spec;
}

OutputSpec parse_output_spec(std::string_view text) {
  auto [name, rest] = split_name(text, "output");
  OutputSpec spec;
  if (const auto frame = take_suffix(rest, kFrames))
    spec.frame = frame->starts_with("rel") ? OutputFrame::relative : OutputFrame::absolute;
  if (const auto quantity = take_suffix(rest, kQuantities))
    spec.quantity = *quantity == "disp"  ? OutputQuantity::displacement
                    : *quantity == "vel" ? OutputQuantity::velocity
                                         : OutputQuantity::acceleration;
  spec.dof = checked_dof(rest, "output", text, "DOF[:disp|vel|acc][:abs|rel]");
  spec.name = name ? *name : spec.dof;
  return spec;
}

std::string to_string(const InputSpec& spec) {
  std::string target;
  switch (spec.kind) {
    case InputKind::torque_pair:
      target = spec.dofs.size() == 2 ? fmt::format("torque({},{})", spec.dofs[0], spec.dofs[1])
                                     : "torque(?)";
      break;
    case InputKind::base_acceleration:
      target = fmt::format("base({})", spec.dofs.empty() ? "?" : spec.dofs[0]);
      break;
    case InputKind::force:
      target = spec.dofs.empty() ? "?" : spec.dofs[0];
      break;
  }
  const std::string role = spec.role == InputRole::disturbance ? ":disturbance" : "";
  return spec.name == target ? target + role : fmt::format("{}={}{}", spec.name, target, role);
}

std::string to_string(const OutputSpec& spec) {
  const std::string name = spec.name == spec.dof ? "" : spec.name + "=";
  return fmt::format("{}{}:{}:{}", name, spec.dof, quantity_word(spec.quantity),
                     spec.frame == OutputFrame::relative ? "rel" : "abs");
}

void check_plant_specs(const std::vector<InputSpec>& inputs,
                       const std::vector<OutputSpec>& outputs) {
  require(!inputs.empty(), "plant: expected at least one input, got none");
  require(!outputs.empty(), "plant: expected at least one output, got none");
  std::vector<std::string> base_directions;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    check_target(inputs[i]);
    for (std::size_t j = 0; j < i; ++j)
      require(inputs[j].name != inputs[i].name,
              "input '{}': expected a unique name, got '{}' also for input '{}'",
              to_string(inputs[i]), inputs[i].name, to_string(inputs[j]));
    if (inputs[i].kind != InputKind::base_acceleration) continue;
    const std::string& direction = inputs[i].dofs.at(0);
    require(std::find(base_directions.begin(), base_directions.end(), direction) ==
                base_directions.end(),
            "input '{}': expected at most one base input per direction, got a second in {}",
            to_string(inputs[i]), direction);
    base_directions.push_back(direction);
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    require(!outputs[i].name.empty() && !outputs[i].dof.empty(),
            "output '{}': expected a name and a DOF, got an empty one", to_string(outputs[i]));
    for (std::size_t j = 0; j < i; ++j)
      require(outputs[j].name != outputs[i].name,
              "output '{}': expected a unique name, got '{}' also for output '{}'",
              to_string(outputs[i]), outputs[i].name, to_string(outputs[j]));
    require(outputs[i].frame == OutputFrame::absolute || !base_directions.empty(),
            "output '{}': expected a relative output only with a base input (base(ux|uy|uz)), "
            "got no base input",
            to_string(outputs[i]));
  }
}

}  // namespace quell
