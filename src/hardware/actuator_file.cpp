// Reader of the actuator-set file (docs/hardware.md): YAML through yaml-cpp, every error a
// FileError naming the file, line, column and field.
#include "quell/hardware/actuator_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "quell/base/error.hpp"
#include "quell/hardware/motor_file.hpp"
#include "quell/yaml/yaml_reader.hpp"

namespace quell::hardware {
namespace {

TorqueEnvelope read_motor(const YamlReader& r, const YAML::Node& n, const std::string& field,
                          const std::string& directory) {
  const std::filesystem::path path = std::filesystem::path(directory) / r.scalar(n, field);
  try {
    return TorqueEnvelope(read_stepper_motor(path.string()));
  } catch (const Error& e) {
    r.fail(n, field, e.what());
  }
}

ActuatorSpec read_actuator(const YamlReader& r, const YAML::Node& n, const std::string& field,
                           const std::string& directory) {
  r.only_keys(n, field, {"control", "limit", "motor", "rate_output", "accel_output", "slew_limit"});
  ActuatorSpec a;
  a.control = r.scalar(r.required(n, "control", field), field + ".control");
  if (bool(n["limit"]) == bool(n["motor"]))
    r.fail(n, field,
           "expected exactly one of 'limit' (an ideal ±limit) and 'motor' (a motor file)");
  if (n["limit"]) a.limit = r.positive(n["limit"], field + ".limit");
  if (n["slew_limit"]) a.slew_limit = r.positive(n["slew_limit"], field + ".slew_limit");
  if (!n["motor"]) {
    for (const char* key : {"rate_output", "accel_output"})
      if (n[key]) r.fail(n[key], field + "." + key, "only a motor reads the joint's motion");
    return a;
  }
  a.motor = read_motor(r, n["motor"], field + ".motor", directory);
  a.rate_output = r.scalar(r.required(n, "rate_output", field), field + ".rate_output");
  if (n["accel_output"]) a.accel_output = r.scalar(n["accel_output"], field + ".accel_output");
  return a;
}

}  // namespace

std::vector<ActuatorSpec> parse_actuators(const std::string& text, const std::string& file,
                                          const std::string& directory) {
  const YamlReader r(file);
  const YAML::Node root = parse_yaml(text, r);
  r.only_keys(root, "", {"name", "description", "actuators"});
  const YAML::Node list = r.required(root, "actuators", "");
  if (!list.IsSequence() || list.size() == 0)
    r.fail(list, "actuators", "expected a list of {control, limit | motor, ...}");
  std::vector<ActuatorSpec> actuators;
  std::set<std::string> controls;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = fmt::format("actuators[{}]", i);
    actuators.push_back(read_actuator(r, list[i], field, directory));
    if (!controls.insert(actuators.back().control).second)
      r.fail(list[i], field + ".control",
             fmt::format("control '{}' has an actuator already", actuators.back().control));
  }
  return actuators;
}

std::vector<ActuatorSpec> read_actuators(const std::string& path) {
  return parse_actuators(read_text_file(path, "actuator file"), path,
                         std::filesystem::path(path).parent_path().string());
}

}  // namespace quell::hardware
