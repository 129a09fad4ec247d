// An identification as JSON (docs/results-json.md "identify"; the form of `quell modes --json`
// for the stabilization diagram, Peeters & De Roeck 2001 §5).
#include "quell/report/identification_json.hpp"

#include "quell/io/json_value.hpp"

namespace quell::report {

using nlohmann::json;

json identified_mode_json(const IdentifiedMode& mode) {
  return {{"frequency_hz", json_number(mode.frequency_hz)},
          {"frequency", json_number(mode.frequency)},
          {"damping", json_number(mode.damping)}};
}

json stabilization_diagram_json(const StabilizationDiagram& diagram) {
  json orders = json::array(), selected = json::array();
  for (const StabilizationOrder& order : diagram.orders) {
    json poles = json::array();
    for (const StabilizationPole& pole : order.poles) {
      json entry = identified_mode_json(pole.mode);
      entry["stable_frequency"] = pole.stable_frequency;
      entry["stable_damping"] = pole.stable_damping;
      entry["stable_shape"] = pole.stable_shape;
      entry["stable"] = pole.stable();
      poles.push_back(entry);
    }
    orders.push_back({{"order", order.order}, {"poles", poles}});
  }
  for (const SelectedMode& mode : diagram.selected) {
    json entry = identified_mode_json(mode.mode);
    entry["stable_orders"] = mode.stable_orders;
    entry["shape"] = json_complex(mode.mode.shape);
    selected.push_back(entry);
  }
  return {{"block_rows", diagram.block_rows}, {"orders", orders}, {"selected", selected}};
}

json identification_json(const study::StudyIdentification& id, const study::IdentifySpec& spec) {
  json modes = json::array(), model_modes = json::array(), pairs = json::array(),
       mac = json::array();
  for (const IdentifiedMode& mode : id.modes) modes.push_back(identified_mode_json(mode));
  for (std::size_t j = 0; j < id.model_modes.size(); ++j)
    model_modes.push_back({{"mode", id.model_modes[j] + 1},
                           {"frequency_hz", json_number(id.model_frequencies_hz(Eigen::Index(j)))},
                           {"damping", json_number(id.model_damping(Eigen::Index(j)))}});
  for (const study::ModePairing& p : id.pairs)
    pairs.push_back({{"identified", p.identified + 1},
                     {"model_mode", id.model_modes[std::size_t(p.model)] + 1},
                     {"frequency_error", json_number(p.frequency_error)},
                     {"mac", json_number(p.mac)}});
  for (Eigen::Index i = 0; i < id.mac.rows(); ++i)
    mac.push_back(json_vector(id.mac.row(i).transpose()));
  constexpr const char* kMethods[] = {"n4sid", "moesp", "vf", "era"};
  return {{"method", kMethods[int(spec.method)]},
          {"Ts", json_number(id.Ts)},
          {"samples", id.samples},
          {"order", id.identified.order},
          {"singular_values", json_vector(id.identified.singular_values)},
          {"modes", modes},
          {"stabilization", stabilization_diagram_json(id.diagram)},
          {"model_modes", model_modes},
          {"pairs", pairs},
          {"mac", mac}};
}

}  // namespace quell::report
