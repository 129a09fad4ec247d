// Reader of the sensor-chain file (docs/hardware.md): YAML through yaml-cpp, every error a
// FileError naming the file, line, column and field.
#include "quell/hardware/sensor_file.hpp"

#include <fmt/format.h>

#include "quell/base/error.hpp"
#include "quell/yaml/yaml_reader.hpp"

namespace quell::hardware {
namespace {

void read_amplifier(const YamlReader& r, const YAML::Node& n, SensorChainSpec& spec) {
  r.only_keys(n, "amplifier", {"model", "sensitivity_v_per_m", "range_v", "noise_v"});
  spec.sensitivity_v_per_m = r.positive(r.required(n, "sensitivity_v_per_m", "amplifier"),
                                        "amplifier.sensitivity_v_per_m");
  spec.range_v = r.positive(r.required(n, "range_v", "amplifier"), "amplifier.range_v");
  if (n["noise_v"]) spec.noise_v = r.non_negative(n["noise_v"], "amplifier.noise_v");
}

Resistor read_resistor(const YamlReader& r, const YAML::Node& n, const std::string& field) {
  r.only_keys(n, field, {"name", "ohms", "between"});
  Resistor resistor;
  resistor.name = r.scalar(r.required(n, "name", field), field + ".name");
  resistor.ohms = r.positive(r.required(n, "ohms", field), field + ".ohms");
  const YAML::Node between = r.required(n, "between", field);
  if (!between.IsSequence() || between.size() != 2)
    r.fail(between, field + ".between", "expected two node names [a, b]");
  resistor.from = r.scalar(between[0], field + ".between[0]");
  resistor.to = r.scalar(between[1], field + ".between[1]");
  if (resistor.from == resistor.to)
    r.fail(between, field + ".between", fmt::format("both ends are node '{}'", resistor.from));
  return resistor;
}

ResistorNetwork read_network(const YamlReader& r, const YAML::Node& n) {
  r.only_keys(n, "network", {"supply_v", "output", "resistors"});
  ResistorNetwork network;
  network.supply_v = r.number(r.required(n, "supply_v", "network"), "network.supply_v");
  network.output = r.scalar(r.required(n, "output", "network"), "network.output");
  const YAML::Node list = r.required(n, "resistors", "network");
  if (!list.IsSequence() || list.size() == 0)
    r.fail(list, "network.resistors", "expected a list of {name, ohms, between: [a, b]}");
  for (std::size_t i = 0; i < list.size(); ++i)
    network.resistors.push_back(read_resistor(r, list[i], fmt::format("network.resistors[{}]", i)));
  return network;
}

void read_adc(const YamlReader& r, const YAML::Node& n, SensorChainSpec& spec) {
  r.only_keys(n, "adc", {"model", "bits", "reference_v", "sample_rate_hz"});
  spec.adc_bits = r.integer(r.required(n, "bits", "adc"), "adc.bits", 1, 24);
  spec.adc_reference_v = r.positive(r.required(n, "reference_v", "adc"), "adc.reference_v");
  spec.sample_rate_hz = r.positive(r.required(n, "sample_rate_hz", "adc"), "adc.sample_rate_hz");
}

}  // namespace

SensorChain parse_sensor_chain(const std::string& text, const std::string& file) {
  const YamlReader r(file);
  const YAML::Node root = parse_yaml(text, r);
  r.only_keys(root, "", {"name", "description", "amplifier", "network", "adc"});
  SensorChainSpec spec;
  spec.name = r.scalar(r.required(root, "name", "sensor"), "name");
  read_amplifier(r, r.required(root, "amplifier", "sensor"), spec);
  spec.network = read_network(r, r.required(root, "network", "sensor"));
  read_adc(r, r.required(root, "adc", "sensor"), spec);
  try {
    return SensorChain(std::move(spec));
  } catch (const InvalidArgument& e) {
    throw FileError(fmt::format("{}: {}", file, e.what()));
  }
}

SensorChain read_sensor_chain(const std::string& path) {
  return parse_sensor_chain(read_text_file(path, "sensor file"), path);
}

}  // namespace quell::hardware
