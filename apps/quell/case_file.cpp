// Reader of the case file of `quell run` (docs/case-file.md), on quell's YAML reader.
#include "case_file.hpp"

#include <filesystem>

#include "quell/base/error.hpp"
#include "quell/yaml/nearest_name.hpp"
#include "quell/yaml/yaml_reader.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;

std::string resolved(const YamlReader& r, const YAML::Node& n, std::string_view field,
                     const fs::path& base) {
  const fs::path path = fs::path(r.scalar(n, field));
  const fs::path full = path.is_absolute() ? path : base / path;
  if (!fs::exists(full)) r.fail(n, field, fmt::format("no such file: {}", full.string()));
  return full.string();
}

std::vector<std::string> strings(const YamlReader& r, const YAML::Node& n, std::string_view field) {
  if (!n.IsSequence() || n.size() == 0) r.fail(n, field, "expected a list of names");
  std::vector<std::string> values;
  for (const auto& item : n) values.push_back(r.scalar(item, field));
  return values;
}

Eigen::Index whole(const YamlReader& r, const YAML::Node& n, std::string_view field) {
  return Eigen::Index(r.count(n, field));
}

void read_model(const YamlReader& r, const YAML::Node& n, const fs::path& base, Case& c) {
  r.only_keys(n, "model",
              {"source", "modes", "zeta", "zeta_per_mode", "rayleigh", "inputs", "outputs", "dofs",
               "participation"});
  c.model.source = resolved(r, r.required(n, "source", "model"), "model.source", base);
  if (n["modes"]) c.model.modes = whole(r, n["modes"], "model.modes");
  const int damping =
      int(bool(n["zeta"])) + int(bool(n["zeta_per_mode"])) + int(bool(n["rayleigh"]));
  if (damping > 1) r.fail(n, "model", "give at most one of zeta, zeta_per_mode and rayleigh");
  if (n["zeta"]) c.model.zeta = r.non_negative(n["zeta"], "model.zeta");
  if (n["zeta_per_mode"])
    c.model.zeta_per_mode = r.numbers(n["zeta_per_mode"], "model.zeta_per_mode");
  if (n["rayleigh"]) {
    c.model.rayleigh = r.numbers(n["rayleigh"], "model.rayleigh");
    if (c.model.rayleigh.size() != 2)
      r.fail(n["rayleigh"], "model.rayleigh", "expected [alpha, beta]");
  }
  c.model.inputs = strings(r, r.required(n, "inputs", "model"), "model.inputs");
  c.model.outputs = strings(r, r.required(n, "outputs", "model"), "model.outputs");
  if (n["dofs"]) c.model.dofs = strings(r, n["dofs"], "model.dofs");
  if (n["participation"])
    c.model.participation = strings(r, n["participation"], "model.participation");
}

ReductionMethod reduction_method(const YamlReader& r, const YAML::Node& n) {
  const std::string text = r.scalar(n, "reduction.method");
  if (text == "matchdc") return ReductionMethod::match_dc;
  if (text == "truncate") return ReductionMethod::truncate;
  if (text == "modal") return ReductionMethod::modal;
  r.fail(n, "reduction.method",
         fmt::format("unknown method '{}'{}", text,
                     suggestion(text, {"matchdc", "truncate", "modal"})));
}

ReductionCase read_reduction(const YamlReader& r, const YAML::Node& n) {
  r.only_keys(n, "reduction", {"method", "order", "tol", "rigid", "truncated_order"});
  ReductionCase red;
  if (n["method"]) red.method = reduction_method(r, n["method"]);
  if (bool(n["order"]) == bool(n["tol"]))
    r.fail(n, "reduction", "give exactly one of order and tol");
  if (n["order"]) red.order = whole(r, n["order"], "reduction.order");
  if (n["tol"]) red.tol = r.positive(n["tol"], "reduction.tol");
  if (n["rigid"]) {
    const YAML::Node rigid = n["rigid"];
    std::string text;
    if (rigid.IsSequence())
      for (const auto& item : rigid)
        text += (text.empty() ? "" : ",") + r.scalar(item, "reduction.rigid");
    else
      text = r.scalar(rigid, "reduction.rigid");
    try {
      red.rigid = RigidSelection::parse(text);
    } catch (const InvalidArgument& e) {
      r.fail(rigid, "reduction.rigid", e.what());
    }
  }
  if (n["truncated_order"])
    red.truncated_order = whole(r, n["truncated_order"], "reduction.truncated_order");
  return red;
}

Excitation read_excitation(const YamlReader& r, const YAML::Node& n) {
  r.only_keys(n, "excitation", {"input", "dt", "duration", "sines"});
  Excitation e{
      .input = r.scalar(r.required(n, "input", "excitation"), "excitation.input"),
      .dt = r.positive(r.required(n, "dt", "excitation"), "excitation.dt"),
      .duration = r.positive(r.required(n, "duration", "excitation"), "excitation.duration")};
  const YAML::Node sines = r.required(n, "sines", "excitation");
  if (!sines.IsSequence() || sines.size() == 0)
    r.fail(sines, "excitation.sines", "expected a list of [amplitude, frequency_hz, phase_rad]");
  for (const auto& s : sines) {
    const std::vector<double> v = r.numbers(s, "excitation.sines");
    if (v.size() != 3)
      r.fail(s, "excitation.sines", "expected [amplitude, frequency_hz, phase_rad]");
    e.sines.push_back({v[0], v[1], v[2]});
  }
  if (e.dt >= e.duration) r.fail(n["dt"], "excitation.dt", "must be smaller than the duration");
  return e;
}

ControllerCase read_controller(const YamlReader& r, const YAML::Node& n) {
  r.only_keys(n, "controller", {"type", "control_input", "q_output", "r", "qn", "rn"});
  const std::string type = r.scalar(r.required(n, "type", "controller"), "controller.type");
  if (type != "lqg")
    r.fail(n["type"], "controller.type",
           fmt::format("unknown type '{}'{}", type, suggestion(type, {"lqg"})));
  ControllerCase c{.control_input = r.scalar(r.required(n, "control_input", "controller"),
                                             "controller.control_input")};
  if (n["q_output"]) c.q_output = r.positive(n["q_output"], "controller.q_output");
  if (n["r"]) c.r = r.positive(n["r"], "controller.r");
  if (n["qn"]) c.qn = r.positive(n["qn"], "controller.qn");
  if (n["rn"]) c.rn = r.positive(n["rn"], "controller.rn");
  return c;
}

}  // namespace

Case read_case(const std::string& path) {
  const YamlReader r(path);
  const YAML::Node root = parse_yaml(read_text_file(path, "case file"), r);
  r.only_keys(root, "case",
              {"title", "model", "reduction", "excitation", "reference", "controller"});
  const fs::path base = fs::path(path).parent_path();
  Case c{.file = path, .title = fs::path(path).stem().string()};
  if (root["title"]) c.title = r.scalar(root["title"], "title");
  read_model(r, r.required(root, "model", "case"), base, c);
  if (root["reduction"]) c.reduction = read_reduction(r, root["reduction"]);
  if (root["excitation"]) c.excitation = read_excitation(r, root["excitation"]);
  if (root["reference"]) {
    const YAML::Node ref = root["reference"];
    r.only_keys(ref, "reference", {"newmark", "gamma"});
    if (ref["newmark"]) c.reference = r.boolean(ref["newmark"], "reference.newmark");
    if (ref["gamma"]) c.newmark_gamma = r.non_negative(ref["gamma"], "reference.gamma");
  }
  if (root["controller"]) c.controller = read_controller(r, root["controller"]);
  return c;
}

}  // namespace quell::cli
