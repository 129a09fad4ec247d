// Reader of the case file of `quell run` (docs/case-file.md), on quell's YAML reader
// (quell/yaml/yaml_reader.hpp): every failure is "FILE:LINE:COLUMN: FIELD: message".
#include "quell/study/case_reader.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "quell/base/error.hpp"
#include "quell/fem/joint_state.hpp"
#include "quell/fem/pose.hpp"
#include "quell/modal/plant_spec.hpp"
#include "quell/yaml/nearest_name.hpp"
#include "quell/yaml/yaml_reader.hpp"

namespace quell::study {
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

// A list of plant specs, each checked by `parse` (its failure placed at the entry).
template <class Parse>
std::vector<std::string> specs(const YamlReader& r, const YAML::Node& n, std::string_view field,
                               Parse parse) {
  std::vector<std::string> texts = strings(r, n, field);
  for (std::size_t k = 0; k < texts.size(); ++k) {
    try {
      (void)parse(texts[k]);
    } catch (const InvalidArgument& e) {
      r.fail(n[k], field, e.what());
    }
  }
  return texts;
}

// Runs `check` on the model's structure file; its InvalidArgument becomes a failure at n.
template <class Check>
void check_on_structure(const YamlReader& r, const YAML::Node& n, const std::string& field,
                        const ModelSpec& model, Check check) {
  try {
    require(is_structure(model), "{} needs a structure file (.yaml) as the model's source", field);
    check(fem::read_structure(model.source));
  } catch (const InvalidArgument& e) {
    r.fail(n, field, e.what());
  }
}

// A pose as {NAME: VALUE, ...} or "NAME=VALUE,..." (the text of quell ss --pose), as text.
std::string joint_values_text(const YamlReader& r, const YAML::Node& n, const std::string& field) {
  if (!n.IsMap()) return r.scalar(n, field);
  std::string text;
  for (const auto& kv : n)
    text += fmt::format("{}{}={}", text.empty() ? "" : ",", kv.first.Scalar(),
                        r.scalar(kv.second, field + "." + kv.first.Scalar()));
  return text;
}

// `pose:` (joint_values_text), checked against the model's structure file (its joint variables
// and ranges).
std::string pose_text(const YamlReader& r, const YAML::Node& n, const ModelSpec& model) {
  const std::string text = joint_values_text(r, n, "model.pose");
  check_on_structure(r, n, "model.pose", model,
                     [&](const fem::Structure& s) { (void)fem::parse_pose(s, text); });
  return text;
}

// `free_joints: [q2, q3]` (or `[]`: all locked) as the text of quell ss --free-joints, checked
// against the model's structure file.
std::string free_joints_text(const YamlReader& r, const YAML::Node& n, const ModelSpec& model) {
  if (!n.IsSequence()) r.fail(n, "model.free_joints", "expected a list of joint names, e.g. [q2]");
  std::vector<std::string> names;
  for (const auto& item : n) names.push_back(r.scalar(item, "model.free_joints"));
  check_on_structure(r, n, "model.free_joints", model,
                     [&](const fem::Structure& s) { (void)fem::with_free_joints(s, names); });
  return names.empty() ? "none" : fmt::format("{}", fmt::join(names, ","));
}

Eigen::Index whole(const YamlReader& r, const YAML::Node& n, std::string_view field) {
  return Eigen::Index(r.count(n, field));
}

void read_model(const YamlReader& r, const YAML::Node& n, const fs::path& base, StudySpec& c) {
  r.only_keys(n, "model",
              {"source", "modes", "zeta", "zeta_per_mode", "rayleigh", "inputs", "outputs", "dofs",
               "participation", "pose", "free_joints"});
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
  c.model.inputs = specs(r, r.required(n, "inputs", "model"), "model.inputs", parse_input_spec);
  c.model.outputs = specs(r, r.required(n, "outputs", "model"), "model.outputs", parse_output_spec);
  if (n["dofs"]) c.model.dofs = strings(r, n["dofs"], "model.dofs");
  if (n["participation"])
    c.model.participation = strings(r, n["participation"], "model.participation");
  if (n["pose"]) c.model.pose = pose_text(r, n["pose"], c.model);
  if (n["free_joints"]) c.model.free_joints = free_joints_text(r, n["free_joints"], c.model);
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

ReductionSpec read_reduction(const YamlReader& r, const YAML::Node& n) {
  r.only_keys(n, "reduction", {"method", "order", "tol", "rigid", "truncated_order"});
  ReductionSpec red;
  if (n["method"]) red.method = reduction_method(r, n["method"]);
  if (bool(n["order"]) == bool(n["tol"]))
    r.fail(n, "reduction", "give exactly one of order and tol");
  if (n["order"]) red.order = whole(r, n["order"], "reduction.order");
  if (n["tol"]) red.tol = r.positive(n["tol"], "reduction.tol");
  if (n["rigid"]) {
    const YAML::Node rigid = n["rigid"];
    std::string text;
    if (rigid.IsSequence()) {
      for (const auto& item : rigid) {
        if (!text.empty()) text += ',';
        text += r.scalar(item, "reduction.rigid");
      }
    } else {
      text = r.scalar(rigid, "reduction.rigid");
    }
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

ExcitationSpec read_excitation(const YamlReader& r, const YAML::Node& n) {
  r.only_keys(n, "excitation", {"input", "dt", "duration", "sines"});
  ExcitationSpec e{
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

// The signal names of the model's input or output specs (already checked by read_model).
std::vector<std::string> input_names(const StudySpec& c) {
  std::vector<std::string> names;
  for (const std::string& text : c.model.inputs) names.push_back(parse_input_spec(text).name);
  return names;
}

std::vector<std::string> output_names(const StudySpec& c) {
  std::vector<std::string> names;
  for (const std::string& text : c.model.outputs) names.push_back(parse_output_spec(text).name);
  return names;
}

// A scalar that must be one of `names` (the nearest one suggested otherwise).
std::string one_of(const YamlReader& r, const YAML::Node& n, std::string_view field,
                   const std::vector<std::string>& names, std::string_view what) {
  const std::string text = r.scalar(n, field);
  if (std::find(names.begin(), names.end(), text) == names.end())
    r.fail(n, field, fmt::format("'{}' is not {}{}", text, what, suggestion(text, names)));
  return text;
}

WeightSpec read_weight_fields(const YamlReader& r, const YAML::Node& n, const std::string& field) {
  if (n.IsScalar()) return {.kind = WeightSpec::Kind::gain, .gain = r.positive(n, field)};
  if (!n.IsMap())
    r.fail(n, field, "expected a gain, {dc, crossover, hf[, magnitude, order]} or {num, den}");
  r.only_keys(n, field, {"dc", "crossover", "hf", "magnitude", "order", "num", "den"});
  if (n["num"] || n["den"]) {
    if (n["dc"] || n["crossover"] || n["hf"])
      r.fail(n, field, "give either num and den or dc, crossover and hf");
    return {.kind = WeightSpec::Kind::transfer_function,
            .num = r.numbers(r.required(n, "num", field), field + ".num"),
            .den = r.numbers(r.required(n, "den", field), field + ".den")};
  }
  WeightSpec w{.kind = WeightSpec::Kind::makeweight,
               .dc = r.positive(r.required(n, "dc", field), field + ".dc"),
               .crossover = r.positive(r.required(n, "crossover", field), field + ".crossover"),
               .hf = r.positive(r.required(n, "hf", field), field + ".hf"),
               .magnitude = 1.0};
  if (n["magnitude"]) {
    const YAML::Node m = n["magnitude"];
    if (m.IsScalar() && m.Scalar() == "geometric")
      w.magnitude.reset();
    else
      w.magnitude = r.positive(m, field + ".magnitude");
  }
  if (n["order"]) w.order = r.integer(n["order"], field + ".order", 1, 8);
  return w;
}

// A weight, checked by building it (makeweight's conditions, a proper transfer function).
WeightSpec read_weight(const YamlReader& r, const YAML::Node& n, const std::string& field) {
  const WeightSpec w = read_weight_fields(r, n, field);
  try {
    (void)weight_model(w);
  } catch (const InvalidArgument& e) {
    r.fail(n, field, e.what());
  }
  return w;
}

HinfSpec read_hinf(const YamlReader& r, const YAML::Node& n, const StudySpec& c) {
  HinfSpec h;
  const YAML::Node controls = r.required(n, "controls", "controller");
  if (!controls.IsSequence() || controls.size() == 0)
    r.fail(controls, "controller.controls", "expected a list of plant inputs");
  for (const auto& item : controls)
    h.controls.push_back(
        one_of(r, item, "controller.controls", input_names(c), "an input of the model"));
  if (n["disturbance_scale"])
    h.disturbance_scale = r.positive(n["disturbance_scale"], "controller.disturbance_scale");
  const YAML::Node weights = r.required(n, "weights", "controller");
  r.only_keys(weights, "controller.weights", {"performance", "effort", "noise"});
  h.performance = read_weight(r, r.required(weights, "performance", "controller.weights"),
                              "controller.weights.performance");
  const YAML::Node effort = r.required(weights, "effort", "controller.weights");
  if (effort.IsSequence()) {
    if (effort.size() != h.controls.size())
      r.fail(effort, "controller.weights.effort",
             fmt::format("expected one weight for every control or a list of {}, got {}",
                         h.controls.size(), effort.size()));
    for (const auto& item : effort)
      h.effort.push_back(read_weight(r, item, "controller.weights.effort"));
  } else {
    h.effort.push_back(read_weight(r, effort, "controller.weights.effort"));
  }
  if (const YAML::Node noise = weights["noise"]) {
    const std::size_t measured = 1 + (n["measured"] ? n["measured"].size() : 0);
    if (noise.IsSequence()) {
      if (noise.size() != measured)
        r.fail(noise, "controller.weights.noise",
               fmt::format("expected one weight for every measured output or a list of {} (the "
                           "output, then measured), got {}",
                           measured, noise.size()));
      for (const auto& item : noise)
        h.noise.push_back(read_weight(r, item, "controller.weights.noise"));
    } else {
      h.noise.push_back(read_weight(r, noise, "controller.weights.noise"));
    }
  }
  return h;
}

ControllerReductionSpec read_controller_reduction(const YamlReader& r, const YAML::Node& n) {
  r.only_keys(n, "controller.reduce", {"order", "method"});
  ControllerReductionSpec red{
      .order = whole(r, r.required(n, "order", "controller.reduce"), "controller.reduce.order")};
  if (n["method"]) {
    const std::string m = one_of(r, n["method"], "controller.reduce.method",
                                 {"matchdc", "truncate"}, "a reduction method");
    red.method = m == "matchdc" ? ModredMethod::match_dc : ModredMethod::truncate;
  }
  return red;
}

DiscretizationSpec read_discretization(const YamlReader& r, const YAML::Node& n) {
  r.only_keys(n, "controller.discretize", {"sample_time", "method"});
  DiscretizationSpec d{.sample_time =
                           r.positive(r.required(n, "sample_time", "controller.discretize"),
                                      "controller.discretize.sample_time")};
  if (n["method"])
    d.method = one_of(r, n["method"], "controller.discretize.method", {"tustin", "zoh"},
                      "a discretization method") == "zoh"
                   ? Discretization::zoh
                   : Discretization::tustin;
  return d;
}

void read_lqg(const YamlReader& r, const YAML::Node& n, const StudySpec& c, ControllerSpec& k) {
  k.control_input = one_of(r, r.required(n, "control_input", "controller"),
                           "controller.control_input", input_names(c), "an input of the model");
  if (n["q_output"]) k.q_output = r.positive(n["q_output"], "controller.q_output");
  if (n["r"]) k.r = r.positive(n["r"], "controller.r");
  if (n["qn"]) k.qn = r.positive(n["qn"], "controller.qn");
  if (n["rn"]) k.rn = r.positive(n["rn"], "controller.rn");
}

ControllerSpec read_controller(const YamlReader& r, const YAML::Node& n, const StudySpec& c) {
  const std::string type = one_of(r, r.required(n, "type", "controller"), "controller.type",
                                  {"lqg", "hinf"}, "a controller type");
  const std::vector<std::string> common{"type",         "output", "relative_to",
                                        "design_order", "reduce", "discretize"};
  std::vector<std::string> keys = common;
  const std::vector<std::string> lqg_keys{"control_input", "q_output", "r", "qn", "rn"};
  const std::vector<std::string> hinf_keys{"controls", "disturbance_scale", "weights", "measured"};
  const auto& own = type == "lqg" ? lqg_keys : hinf_keys;
  keys.insert(keys.end(), own.begin(), own.end());
  r.only_keys(n, "controller", keys);
  ControllerSpec k{.type = type == "lqg" ? ControllerSpec::Type::lqg : ControllerSpec::Type::hinf,
                   .output = output_names(c).front()};
  if (k.type == ControllerSpec::Type::lqg)
    read_lqg(r, n, c, k);
  else
    k.hinf = read_hinf(r, n, c);
  if (n["output"])
    k.output =
        one_of(r, n["output"], "controller.output", output_names(c), "an output of the model");
  if (n["relative_to"]) k.relative_to = r.scalar(n["relative_to"], "controller.relative_to");
  if (const YAML::Node measured = n["measured"]) {
    if (!measured.IsSequence() || measured.size() == 0)
      r.fail(measured, "controller.measured", "expected a list of outputs");
    for (const auto& item : measured) {
      k.measured.push_back(
          one_of(r, item, "controller.measured", output_names(c), "an output of the model"));
      if (k.measured.back() == k.output ||
          std::count(k.measured.begin(), k.measured.end(), k.measured.back()) > 1)
        r.fail(item, "controller.measured",
               fmt::format("'{}' is measured twice (controller.output is measured already)",
                           k.measured.back()));
    }
  }
  if (n["design_order"]) k.design_order = whole(r, n["design_order"], "controller.design_order");
  if (n["reduce"]) k.reduce = read_controller_reduction(r, n["reduce"]);
  if (n["discretize"]) k.discretize = read_discretization(r, n["discretize"]);
  return k;
}

DisturbanceSpec::Signal signal_kind(const YamlReader& r, const YAML::Node& n) {
  const std::vector<std::string> names{"uniform", "gaussian", "sine", "stepped",
                                       "swept",   "iso8608",  "csv"};
  const std::string text = one_of(r, n, "disturbance.signal", names, "a signal");
  return DisturbanceSpec::Signal(std::find(names.begin(), names.end(), text) - names.begin());
}

// The fields of each signal beyond input, signal, dt, duration, hold and seed.
std::vector<std::string> signal_keys(DisturbanceSpec::Signal s) {
  using Signal = DisturbanceSpec::Signal;
  switch (s) {
    case Signal::uniform:
    case Signal::gaussian:
      return {"amplitude"};
    case Signal::sine:
      return {"amplitude", "frequency"};
    case Signal::stepped:
      return {"amplitude", "frequencies", "dwell"};
    case Signal::swept:
      return {"amplitude", "f0", "f1", "law"};
    case Signal::iso8608:
      return {"road_class", "speed"};
    case Signal::csv:
      return {"file", "column"};
  }
  return {};
}

void read_signal_fields(const YamlReader& r, const YAML::Node& n, const fs::path& base,
                        DisturbanceSpec& d) {
  using Signal = DisturbanceSpec::Signal;
  if (n["amplitude"]) d.amplitude = r.non_negative(n["amplitude"], "disturbance.amplitude");
  if (d.signal == Signal::sine)
    d.frequency = r.positive(r.required(n, "frequency", "disturbance"), "disturbance.frequency");
  if (d.signal == Signal::stepped) {
    d.frequencies =
        r.numbers(r.required(n, "frequencies", "disturbance"), "disturbance.frequencies");
    d.dwell = r.positive(r.required(n, "dwell", "disturbance"), "disturbance.dwell");
  }
  if (d.signal == Signal::swept) {
    d.f0 = r.non_negative(r.required(n, "f0", "disturbance"), "disturbance.f0");
    d.f1 = r.non_negative(r.required(n, "f1", "disturbance"), "disturbance.f1");
    if (n["law"]) {
      const std::string law =
          one_of(r, n["law"], "disturbance.law", {"linear", "logarithmic"}, "a sweep law");
      d.law = parse_sweep_law(law);
    }
  }
  if (d.signal == Signal::iso8608) {
    if (n["road_class"]) {
      try {
        d.road_class = parse_road_class(r.scalar(n["road_class"], "disturbance.road_class"));
      } catch (const InvalidArgument& e) {
        r.fail(n["road_class"], "disturbance.road_class", e.what());
      }
    }
    if (n["speed"]) d.speed = r.positive(n["speed"], "disturbance.speed");
  }
  if (d.signal == Signal::csv) {
    d.file = resolved(r, r.required(n, "file", "disturbance"), "disturbance.file", base);
    if (n["column"]) d.column = r.scalar(n["column"], "disturbance.column");
  }
}

DisturbanceSpec read_disturbance(const YamlReader& r, const YAML::Node& n, const fs::path& base,
                                 const StudySpec& c) {
  std::vector<std::string> keys{"input", "signal", "dt", "duration", "hold", "seed"};
  const DisturbanceSpec::Signal signal =
      n.IsMap() && n["signal"] ? signal_kind(r, n["signal"]) : DisturbanceSpec::Signal::uniform;
  const std::vector<std::string> own = signal_keys(signal);
  keys.insert(keys.end(), own.begin(), own.end());
  r.only_keys(n, "disturbance", keys);
  DisturbanceSpec d{
      .input = one_of(r, r.required(n, "input", "disturbance"), "disturbance.input", input_names(c),
                      "an input of the model"),
      .signal = signal,
      .dt = r.positive(r.required(n, "dt", "disturbance"), "disturbance.dt"),
      .duration = r.positive(r.required(n, "duration", "disturbance"), "disturbance.duration")};
  if (n["hold"]) d.hold = r.positive(n["hold"], "disturbance.hold");
  if (n["seed"]) d.seed = std::uint64_t(r.integer(n["seed"], "disturbance.seed", 0, 2147483647));
  read_signal_fields(r, n, base, d);
  if (d.dt >= d.duration) r.fail(n["dt"], "disturbance.dt", "must be smaller than the duration");
  return d;
}

VibrationSpec read_vibration(const YamlReader& r, const YAML::Node& n) {
  r.only_keys(n, "vibration", {"fmin", "fmax", "points", "min_prominence_db", "max_peaks"});
  VibrationSpec v;
  if (n["fmin"]) v.fmin = r.positive(n["fmin"], "vibration.fmin");
  if (n["fmax"]) v.fmax = r.positive(n["fmax"], "vibration.fmax");
  if (v.fmax && *v.fmax <= v.fmin)
    r.fail(n["fmax"], "vibration.fmax", "must be larger than vibration.fmin");
  if (n["points"]) v.points = r.integer(n["points"], "vibration.points", 10, 100000);
  if (n["min_prominence_db"])
    v.min_prominence_db = r.non_negative(n["min_prominence_db"], "vibration.min_prominence_db");
  if (n["max_peaks"])
    v.max_peaks = std::size_t(r.integer(n["max_peaks"], "vibration.max_peaks", 0, 100));
  return v;
}

HardwareSpec read_hardware(const YamlReader& r, const YAML::Node& n, const fs::path& base) {
  r.only_keys(n, "hardware", {"actuators", "sensor", "delay", "outputs"});
  HardwareSpec h;
  if (n["actuators"]) h.actuators = resolved(r, n["actuators"], "hardware.actuators", base);
  if (n["sensor"]) h.sensor = resolved(r, n["sensor"], "hardware.sensor", base);
  if (n["delay"]) h.delay = r.non_negative(n["delay"], "hardware.delay");
  if (n["outputs"]) h.outputs = specs(r, n["outputs"], "hardware.outputs", parse_output_spec);
  return h;
}

// `data:` one record or a list of them (experiments), each resolved against the case file.
std::vector<std::string> records(const YamlReader& r, const YAML::Node& n, const fs::path& base) {
  if (n.IsScalar()) return {resolved(r, n, "identify.data", base)};
  if (!n.IsSequence() || n.size() == 0)
    r.fail(n, "identify.data", "expected a record file or a list of them (experiments)");
  std::vector<std::string> files;
  for (const auto& item : n) files.push_back(resolved(r, item, "identify.data", base));
  return files;
}

void read_identify_orders(const YamlReader& r, const YAML::Node& n, IdentifySpec& id) {
  if (const YAML::Node order = n["order"]; order && !(order.IsScalar() && order.Scalar() == "auto"))
    id.order = whole(r, order, "identify.order");
  if (const YAML::Node orders = n["orders"]) {
    const std::vector<double> v = r.numbers(orders, "identify.orders");
    if (v.size() != 2 || v[0] < 1 || v[1] <= v[0] || v[0] != std::floor(v[0]) ||
        v[1] != std::floor(v[1]))
      r.fail(orders, "identify.orders", "expected [MIN, MAX], whole numbers with 1 <= MIN < MAX");
    id.min_order = Eigen::Index(v[0]);
    id.max_order = Eigen::Index(v[1]);
  }
  if (n["block_rows"]) id.block_rows = whole(r, n["block_rows"], "identify.block_rows");
}

void read_identify_handling(const YamlReader& r, const YAML::Node& n, RecordHandling& h) {
  if (n["resample"]) h.resample = r.positive(n["resample"], "identify.resample");
  if (n["detrend"])
    h.detrend =
        parse_trend(one_of(r, n["detrend"], "identify.detrend", {"mean", "linear"}, "a trend"));
  if (n["decimate"]) h.decimate = whole(r, n["decimate"], "identify.decimate");
}

IdentifySpec read_identify(const YamlReader& r, const YAML::Node& n, const fs::path& base,
                           const StudySpec& c) {
  const std::vector<std::string> methods{"n4sid", "moesp", "vf", "era"};
  const std::string method = n.IsMap() && n["method"] ? one_of(r, n["method"], "identify.method",
                                                               methods, "an identification method")
                                                      : "n4sid";
  IdentifySpec id{.method = IdentifySpec::Method(std::find(methods.begin(), methods.end(), method) -
                                                 methods.begin())};
  if (id.method == IdentifySpec::Method::vf) {
    r.only_keys(n, "identify",
                {"frf", "fs", "outputs", "method", "order", "model_outputs", "model_input"});
    id.frf = resolved(r, r.required(n, "frf", "identify"), "identify.frf", base);
    id.fs = r.positive(r.required(n, "fs", "identify"), "identify.fs");
    id.outputs = strings(r, r.required(n, "outputs", "identify"), "identify.outputs");
    id.order = whole(r, r.required(n, "order", "identify"), "identify.order");
  } else if (id.method == IdentifySpec::Method::era) {
    r.only_keys(n, "identify",
                {"data", "outputs", "method", "order", "orders", "free_decay", "model_outputs",
                 "model_input"});
    id.data = {resolved(r, r.required(n, "data", "identify"), "identify.data", base)};
    id.outputs = strings(r, r.required(n, "outputs", "identify"), "identify.outputs");
    read_identify_orders(r, n, id);
    if (n["free_decay"]) id.free_decay = r.boolean(n["free_decay"], "identify.free_decay");
  } else {
    r.only_keys(n, "identify",
                {"data", "inputs", "outputs", "method", "order", "orders", "block_rows", "resample",
                 "detrend", "decimate", "sensor", "model_outputs", "model_input"});
    id.data = records(r, r.required(n, "data", "identify"), base);
    id.inputs = strings(r, r.required(n, "inputs", "identify"), "identify.inputs");
    id.outputs = strings(r, r.required(n, "outputs", "identify"), "identify.outputs");
    read_identify_orders(r, n, id);
    read_identify_handling(r, n, id.handling);
    if (n["sensor"]) id.sensor = resolved(r, n["sensor"], "identify.sensor", base);
  }
  if (n["model_outputs"]) (void)strings(r, n["model_outputs"], "identify.model_outputs");
  const YAML::Node sensors = n["model_outputs"] ? n["model_outputs"] : n["outputs"];
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    const std::string name = one_of(r, sensors[k], "identify.model_outputs", output_names(c),
                                    "an output of the model (name the model output each "
                                    "record output measures in identify.model_outputs)");
    if (n["model_outputs"]) id.model_outputs.push_back(name);
  }
  if (id.model_outputs.size() > 0 && id.model_outputs.size() != id.outputs.size())
    r.fail(n["model_outputs"], "identify.model_outputs",
           fmt::format("expected one model output per record output ({}), got {}",
                       id.outputs.size(), id.model_outputs.size()));
  if (n["model_input"])
    id.model_input = one_of(r, n["model_input"], "identify.model_input", input_names(c),
                            "an input of the model");
  return id;
}

UncertainParameterSpec read_parameter(const YamlReader& r, const YAML::Node& n,
                                      const StudySpec& c) {
  const std::string field = "uncertainty.parameters";
  r.only_keys(n, field,
              {"name", "mass", "stiffness", "damping", "gain", "nominal", "range", "percent"});
  UncertainParameterSpec p{.name = r.scalar(r.required(n, "name", field), field + ".name")};
  if (int(bool(n["mass"])) + int(bool(n["stiffness"])) + int(bool(n["damping"])) +
          int(bool(n["gain"])) !=
      1)
    r.fail(n, field,
           fmt::format("{}: give exactly one of mass (an output), stiffness (a mode), damping "
                       "(a mode) and gain (an input)",
                       p.name));
  if (n["mass"]) {
    p.output = one_of(r, n["mass"], field + ".mass", output_names(c), "an output of the model");
  } else if (n["gain"]) {
    p.kind = UncertainParameterSpec::Kind::gain;
    p.input = one_of(r, n["gain"], field + ".gain", input_names(c), "an input of the model");
  } else if (n["stiffness"]) {
    p.kind = UncertainParameterSpec::Kind::stiffness;
    p.mode = Eigen::Index(r.integer(n["stiffness"], field + ".stiffness", 1, 100000));
  } else {
    p.kind = UncertainParameterSpec::Kind::damping;
    p.mode = Eigen::Index(r.integer(n["damping"], field + ".damping", 1, 100000));
  }
  if (n["nominal"]) p.nominal = r.number(n["nominal"], field + ".nominal");
  if (bool(n["range"]) == bool(n["percent"]))
    r.fail(n, field, fmt::format("{}: give exactly one of range and percent", p.name));
  if (n["percent"]) p.percent = r.positive(n["percent"], field + ".percent");
  if (n["range"]) {
    const std::vector<double> range = r.numbers(n["range"], field + ".range");
    if (range.size() != 2 || !(range[0] < range[1]))
      r.fail(n["range"], field + ".range",
             fmt::format("{}: expected [lower, upper] with lower < upper", p.name));
    if (p.kind == UncertainParameterSpec::Kind::damping && range[0] < 0.0)
      r.fail(
          n["range"], field + ".range",
          fmt::format("{}: a damping ratio's range must be >= 0, got lower {}", p.name, range[0]));
    p.lower = range[0];
    p.upper = range[1];
  }
  return p;
}

// The controller's control inputs (none without a controller: the case then fails on that).
std::vector<std::string> control_inputs(const StudySpec& c) {
  if (!c.controller) return {};
  if (c.controller->type == ControllerSpec::Type::lqg) return {c.controller->control_input};
  return c.controller->hinf.controls;
}

DelaySpec read_delay(const YamlReader& r, const YAML::Node& n, const StudySpec& c) {
  const std::string field = "uncertainty.parameters";
  r.only_keys(n, field, {"name", "delay", "inputs"});
  DelaySpec d{.name = r.scalar(r.required(n, "name", field), field + ".name"),
              .max_delay = r.positive(n["delay"], field + ".delay")};
  if (n["inputs"]) {
    (void)strings(r, n["inputs"], field + ".inputs");
    for (const auto& input : n["inputs"]) {
      d.inputs.push_back(one_of(r, input, field + ".inputs", control_inputs(c),
                                "a control input of the controller"));
      if (std::count(d.inputs.begin(), d.inputs.end(), d.inputs.back()) > 1)
        r.fail(input, field + ".inputs",
               fmt::format("{}: '{}' is named twice", d.name, d.inputs.back()));
    }
  }
  return d;
}

// A pose as text that parse_pose reads back to the same values (radians and metres, fmt's
// shortest round trip).
std::string exact_pose_text(const fem::Pose& pose) {
  std::vector<std::string> items;
  for (const auto& [name, value] : pose.values) items.push_back(fmt::format("{}={}", name, value));
  return fmt::format("{}", fmt::join(items, ","));
}

// One entry of `uncertainty.poses`: {NAME: VALUE, ...}, "NAME=VALUE,..." or the sweep of one joint
// variable "NAME=START:STEP:STOP" (fem::parse_pose_sweep), over the model's pose `base`.
std::vector<fem::Pose> entry_poses(const YamlReader& r, const YAML::Node& n,
                                   const fem::Structure& s, const fem::Pose& base) {
  const std::string text = joint_values_text(r, n, "uncertainty.poses");
  if (text.find(':') != std::string::npos) return fem::parse_pose_sweep(s, text, base);
  fem::Pose pose = base;
  for (const auto& [name, value] : fem::parse_pose(s, text).values) pose.values[name] = value;
  return {pose};
}

// `uncertainty.poses`: a list of poses and sweeps, checked against the model's structure file.
std::vector<UncertainPose> read_poses(const YamlReader& r, const YAML::Node& n,
                                      const StudySpec& c) {
  if (!n.IsSequence() || n.size() == 0)
    r.fail(n, "uncertainty.poses",
           "expected a list of poses, e.g. [{q3: 30deg}, \"q3=-30:15:30deg\"]");
  std::vector<UncertainPose> poses;
  for (const auto& item : n)
    check_on_structure(r, item, "uncertainty.poses", c.model, [&](const fem::Structure& s) {
      const fem::Pose base = c.model.pose.empty() ? fem::Pose{} : fem::parse_pose(s, c.model.pose);
      for (const fem::Pose& p : entry_poses(r, item, s, base))
        poses.push_back({.pose = exact_pose_text(p), .label = fem::format_pose(s, p)});
    });
  return poses;
}

UncertaintySpec read_uncertainty(const YamlReader& r, const YAML::Node& n, const StudySpec& c) {
  r.only_keys(n, "uncertainty", {"parameters", "samples", "seed", "certify", "poses"});
  const YAML::Node list = r.required(n, "parameters", "uncertainty");
  if (!list.IsSequence() || list.size() == 0)
    r.fail(list, "uncertainty.parameters", "expected a list of parameters");
  UncertaintySpec u;
  std::vector<std::string> names;
  for (const auto& item : list) {
    if (item.IsMap() && item["delay"]) {
      u.delays.push_back(read_delay(r, item, c));
      names.push_back(u.delays.back().name);
    } else {
      u.parameters.push_back(read_parameter(r, item, c));
      names.push_back(u.parameters.back().name);
    }
    if (std::count(names.begin(), names.end(), names.back()) > 1)
      r.fail(item, "uncertainty.parameters", fmt::format("'{}' is named twice", names.back()));
  }
  if (n["samples"]) u.samples = r.integer(n["samples"], "uncertainty.samples", 1, 1000000);
  if (n["seed"]) u.seed = std::uint64_t(r.integer(n["seed"], "uncertainty.seed", 0, 2147483647));
  if (n["certify"]) u.certify = r.boolean(n["certify"], "uncertainty.certify");
  if (n["poses"]) u.poses = read_poses(r, n["poses"], c);
  return u;
}

}  // namespace

StudySpec read_case_file(const std::string& path) {
  return parse_case(read_text_file(path, "case file"), path);
}

StudySpec parse_case(std::string_view text, const std::string& source_name) {
  const std::string& path = source_name;
  const YamlReader r(path);
  const YAML::Node root = parse_yaml(text, r);
  r.only_keys(root, "case",
              {"title", "model", "reduction", "excitation", "reference", "controller",
               "disturbance", "vibration", "hardware", "identify", "uncertainty"});
  const fs::path base = fs::path(path).parent_path();
  StudySpec c{.file = path, .title = fs::path(path).stem().string()};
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
  if (root["controller"]) c.controller = read_controller(r, root["controller"], c);
  if (root["disturbance"]) c.disturbance = read_disturbance(r, root["disturbance"], base, c);
  if (root["vibration"]) c.vibration = read_vibration(r, root["vibration"]);
  if (c.controller && c.disturbance && c.controller->type == ControllerSpec::Type::hinf) {
    const auto& controls = c.controller->hinf.controls;
    if (std::find(controls.begin(), controls.end(), c.disturbance->input) != controls.end())
      r.fail(root["controller"]["controls"], "controller.controls",
             fmt::format("'{}' is the disturbance input (disturbance.input): an H-infinity "
                         "controller drives other inputs",
                         c.disturbance->input));
  }
  if (root["hardware"]) {
    c.hardware = read_hardware(r, root["hardware"], base);
    if (!c.controller || !c.disturbance)
      r.fail(root["hardware"], "hardware",
             "needs a controller and a disturbance (the loop runs at disturbance.dt)");
  }
  if (root["identify"]) c.identify = read_identify(r, root["identify"], base, c);
  if (root["uncertainty"]) {
    c.uncertainty = read_uncertainty(r, root["uncertainty"], c);
    if (!c.controller) r.fail(root["uncertainty"], "uncertainty", "needs a controller");
  }
  if (c.controller && !c.disturbance && !c.excitation)
    r.fail(root["controller"], "controller",
           "needs a disturbance (or an excitation) for the closed-loop runs");
  return c;
}

}  // namespace quell::study
