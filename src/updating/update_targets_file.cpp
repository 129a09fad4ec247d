// Reader of the update-targets file (docs/update-targets.md), with yaml-cpp: the measured
// frequencies of FE model updating (Friswell and Mottershead 1995, ch. 7) and their pairing.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "quell/updating/update_targets.hpp"
#include "quell/yaml/nearest_name.hpp"
#include "quell/yaml/yaml_reader.hpp"

namespace quell {
namespace {

constexpr ModeKind kKinds[] = {ModeKind::vertical, ModeKind::lateral, ModeKind::axial,
                               ModeKind::torsional};

TargetPairing read_pairing(const YamlReader& r, const YAML::Node& n) {
  const std::string name = r.scalar(n, "pairing");
  if (name == "order") return TargetPairing::order;
  if (name == "mode") return TargetPairing::mode;
  if (name == "kind") return TargetPairing::kind;
  if (name == "mac") return TargetPairing::mac;
  r.fail(n, "pairing",
         fmt::format("unknown pairing '{}'{}", name,
                     suggestion(name, {"order", "mode", "kind", "mac"})));
}

std::string_view pairing_name(TargetPairing p) {
  return p == TargetPairing::order  ? "order"
         : p == TargetPairing::mode ? "mode"
         : p == TargetPairing::kind ? "kind"
                                    : "mac";
}

// One of kKinds, or the name of a structure's part (ModeKind::part, `ball_screw`) unless it is
// near one of kKinds' names (a misspelt kind).
void read_kind(const YamlReader& r, const YAML::Node& n, const std::string& field,
               FrequencyTarget& target) {
  const std::string name = r.scalar(n, field);
  std::vector<std::string> names;
  for (ModeKind k : kKinds) {
    if (mode_kind_name(k) == name) {
      target.kind = k;
      return;
    }
    names.emplace_back(mode_kind_name(k));
  }
  // A misspelt kind is "did you mean" (suggestion's closeness: edit distance ≤ max(2, n/3)).
  if (const std::string near = suggestion(name, names); near.starts_with(" (did you mean") ||
                                                        name == "rigid" ||
                                                        name.find_first_of("@: ") != name.npos)
    r.fail(n, field,
           fmt::format("unknown kind '{}'{} (or the name of a part of the structure)", name, near));
  target.kind = ModeKind::part;
  target.part = name;
}

FrequencyTarget read_target(const YamlReader& r, const YAML::Node& n, const std::string& field,
                            const UpdateTargets& t) {
  r.only_keys(n, field, {"frequency", "weight", "mode", "kind", "shape"});
  FrequencyTarget target;
  target.frequency = r.positive(r.required(n, "frequency", field), field + ".frequency");
  if (n["weight"]) target.weight = r.positive(n["weight"], field + ".weight");
  for (const char* key : {"mode", "kind", "shape"}) {
    const std::string_view pairing = std::string_view(key) == "shape" ? "mac" : key;
    if (n[key] && pairing != pairing_name(t.pairing))
      r.fail(n[key], field + "." + key,
             fmt::format("'{}' is for pairing {}, but the file pairs by {}", key, pairing,
                         pairing_name(t.pairing)));
  }
  if (t.pairing == TargetPairing::mode)
    target.mode = r.count(r.required(n, "mode", field), field + ".mode");
  if (t.pairing == TargetPairing::kind)
    read_kind(r, r.required(n, "kind", field), field + ".kind", target);
  if (t.pairing == TargetPairing::mac) {
    const YAML::Node shape = r.required(n, "shape", field);
    const std::vector<double> values = r.numbers(shape, field + ".shape");
    if (values.size() != t.dofs.size())
      r.fail(shape, field + ".shape",
             fmt::format("expected {} values (one per entry of dofs), found {}", t.dofs.size(),
                         values.size()));
    target.shape = Eigen::Map<const Vector>(values.data(), Eigen::Index(values.size()));
    if (target.shape.squaredNorm() == 0.0)
      r.fail(shape, field + ".shape", "a mode row of zeros has no MAC with any mode");
  }
  return target;
}

}  // namespace

std::string_view target_kind_name(const FrequencyTarget& target) {
  return target.kind == ModeKind::part ? std::string_view(target.part)
                                       : mode_kind_name(target.kind);
}

UpdateTargets parse_update_targets(std::string_view text, std::string_view file) {
  const YamlReader r{std::string(file)};
  const YAML::Node root = parse_yaml(text, r);
  r.only_keys(root, "", {"pairing", "dofs", "mac_threshold", "targets"});
  UpdateTargets t;
  if (root["pairing"]) t.pairing = read_pairing(r, root["pairing"]);
  if (t.pairing == TargetPairing::mac) {
    const YAML::Node dofs = r.required(root, "dofs", "");
    if (!dofs.IsSequence() || dofs.size() == 0)
      r.fail(dofs, "dofs", "expected a list of DOF addresses (tip:uy, ...)");
    for (std::size_t i = 0; i < dofs.size(); ++i)
      t.dofs.push_back(r.scalar(dofs[i], fmt::format("dofs[{}]", i)));
  } else if (root["dofs"]) {
    r.fail(root["dofs"], "dofs", "dofs are for pairing mac");
  }
  if (root["mac_threshold"]) {
    t.mac_threshold = r.number(root["mac_threshold"], "mac_threshold");
    if (!(t.mac_threshold >= 0.0 && t.mac_threshold <= 1.0))
      r.fail(root["mac_threshold"], "mac_threshold",
             fmt::format("must be in [0, 1], found {}", t.mac_threshold));
  }
  const YAML::Node targets = r.required(root, "targets", "");
  if (!targets.IsSequence() || targets.size() == 0)
    r.fail(targets, "targets", "expected a non-empty list of {frequency: HZ, ...}");
  for (std::size_t i = 0; i < targets.size(); ++i)
    t.targets.push_back(read_target(r, targets[i], fmt::format("targets[{}]", i), t));
  return t;
}

UpdateTargets read_update_targets(const std::filesystem::path& file) {
  return parse_update_targets(read_text_file(file), file.string());
}

}  // namespace quell
