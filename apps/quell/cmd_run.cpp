// quell run: one case file (docs/case-file.md) from the model to a report. Stages: model and modal
// state space (mode shapes) → reduction (balanced / modal, rigid modes split off; HSV and
// Gramians, thesis Figs. 3.9–3.16) → comparison with the full model and the Newmark reference
// (thesis eq. 3-47) → LQG or H∞ controller on the reduced model, verified on the full one
// (FOL/FCL/ROL/RCL, run_control.cpp) → vibration evaluation (run_vibration.cpp) → the sampled
// loop with actuators, sensor and delay (run_hardware.cpp) → report.html, results.json, models
// (.mat), time series (.csv) and figures (.svg, gnuplot). Everything is written into a temporary
// directory next to OUT and moved into place at the end, so OUT never holds a half-written run.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <random>

#include "case_file.hpp"
#include "commands.hpp"
#include "gnuplot.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/structure.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/modal/second_order_model.hpp"
#include "quell/reduction/balreal.hpp"
#include "quell/simulation/compare_models.hpp"
#include "quell/simulation/newmark.hpp"
#include "quell/simulation/time_response.hpp"
#include "report.hpp"
#include "run_control.hpp"
#include "run_hardware.hpp"
#include "run_vibration.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Index = Eigen::Index;

constexpr Eigen::Index kModeShapes = 6;  // mode shapes drawn in the report

struct RunOptions {
  std::string case_file;
  std::string output;
};

// Progress on stderr: one line per stage.
class Progress {
 public:
  explicit Progress(int stages) : stages_(stages) {}
  void stage(std::string_view what) {
    current_ = what;
    fmt::print(stderr, "run: [{}/{}] {}\n", ++done_, stages_, what);
  }
  const std::string& current() const { return current_; }

 private:
  int stages_;
  int done_ = 0;
  std::string current_;
};

Index index_of(const std::vector<std::string>& names, const std::string& name,
               std::string_view what) {
  const auto it = std::find(names.begin(), names.end(), name);
  require(it != names.end(), "{} '{}' is not a plant input (inputs: {})", what, name,
          fmt::join(names, ", "));
  return Index(it - names.begin());
}

// The plant, read once: the specs, the FE model of a structure (for the Newmark reference), its
// modes and the modal state space.
struct Plant {
  PlantSpecs specs;
  std::optional<fem::FeModel> fe;
  ModalModel modes;
  ModalPlant full;
};

Plant build_plant(const Case& c) {
  PlantSpecs specs = plant_specs(c.model);
  std::optional<fem::FeModel> fe;
  if (is_structure(c.model)) fe = fem::assemble(fem::read_structure(c.model.source));
  ModalModel modes = fe ? structure_modes(*fe, c.model, specs) : imported_modes(c.model);
  ModalPlant full = modal_state_space(modes, specs.inputs, specs.outputs, modal_damping(c.model));
  return {std::move(specs), std::move(fe), std::move(modes), std::move(full)};
}

// The excitation as a TimeSeries over the plant's inputs (zero except at the excited one).
TimeSeries excitation_series(const Excitation& e, const StateSpace& sys) {
  const Index excited = index_of(sys.input_names(), e.input, "excitation.input");
  const Index samples = Index(std::floor(e.duration / e.dt + 1e-9)) + 1;
  const Vector t = Vector::LinSpaced(samples, 0.0, e.dt * double(samples - 1));
  Matrix u = Matrix::Zero(samples, sys.nu());
  for (const SineComponent& s : e.sines)
    u.col(excited).array() +=
        s.amplitude * (2.0 * std::numbers::pi * s.frequency_hz * t.array() + s.phase).sin();
  return TimeSeries(t, u, sys.input_names());
}

// Thesis Figs. 3.9–3.16: the Gramian diagonals of the oscillatory part, unbalanced and balanced.
void gramians(const StateSpace& oscillatory, const fs::path& dir, Figures& figures) {
  const BalancedRealization bal = minimal_balreal(oscillatory);
  gramian_figure(bal.wo_diagonal, bal.wc_diagonal, bal.balanced_wo_diagonal,
                 bal.balanced_wc_diagonal, dir / "gramians.svg");
  figures.push_back({"gramians.svg",
                     fmt::format("Gramian diagonals of the {} oscillatory states: unbalanced "
                                 "(modal) and balanced (thesis Figs. 3.9-3.16)",
                                 oscillatory.nx()),
                     "reduction"});
}

json reduction_stage(const Case& c, const StateSpace& full, const fs::path& dir,
                     std::vector<std::pair<std::string, StateSpace>>& models, Figures& figures) {
  const ReductionCase& r = *c.reduction;
  const ReductionResult red =
      reduce(full, {.method = r.method, .order = r.order, .tol = r.tol, .rigid = r.rigid});
  write_model(red.sys, dir / "reduced.mat");
  models.emplace_back("reduced", red.sys);
  json result{{"order", red.order},
              {"rigid_states", red.split.rigid.nx()},
              {"hsv", json_vector(red.hsv)},
              {"warnings", red.warnings}};
  result["error_bound"] = json_number(red.error_bound);
  result["hinf_error"] = json_number(red.hinf_error);
  result["dc_gain_error"] = json_number(red.dc_gain_error);
  if (red.hsv.size() > 0) {
    hsv_figure(red.hsv, red.order - red.split.rigid.nx(), dir / "hsv.svg");
    figures.push_back(
        {"hsv.svg", "Hankel singular values of the oscillatory part (kept in blue)", "reduction"});
    gramians(red.split.oscillatory, dir, figures);
  }
  if (r.truncated_order) {
    const ReductionResult truncated =
        reduce(full, {.method = ReductionMethod::modal, .order = *r.truncated_order});
    write_model(truncated.sys, dir / "truncated.mat");
    models.emplace_back("truncated", truncated.sys);
    result["truncated_order"] = truncated.order;
  }
  return result;
}

SecondOrderSystem reference_model(const Case& c, const Plant& plant) {
  const PlantSpecs& specs = plant.specs;
  if (plant.fe)
    return second_order_model(*plant.fe, specs.inputs, specs.outputs, rayleigh_damping(c.model));
  return second_order_model(plant.modes, specs.inputs, specs.outputs, modal_damping(c.model));
}

json comparison_stage(const Case& c, const Plant& plant, const TimeSeries& u,
                      const std::vector<std::pair<std::string, StateSpace>>& models,
                      const fs::path& dir, Figures& figures) {
  const std::string output = plant.full.sys.output_names().front();
  std::vector<StateSpace> systems;
  for (const auto& [name, sys] : models) systems.push_back(sys);
  std::vector<TimeSeries> responses;
  for (const StateSpace& sys : systems) responses.push_back(lsim(sys, u, {.hold = InputHold::foh}));
  json result{{"output", output}};
  std::vector<std::string> names;
  for (const auto& [name, sys] : models) names.push_back(name);
  if (c.reference) {
    const TimeSeries reference = newmark(reference_model(c, plant), u, {.gamma = c.newmark_gamma});
    write_csv(dir / "reference.csv", reference);
    const ModelComparison cmp = compare_models(reference, systems, u, output, InputHold::foh);
    json table = json::array();
    for (std::size_t k = 0; k < names.size(); ++k)
      table.push_back({{"model", names[k]},
                       {"rms", json_number(cmp.rms(Index(k)))},
                       {"normalized_rms", json_number(cmp.normalized_rms(Index(k)))}});
    result["normalized_rms"] = table;
    responses.insert(responses.begin(), reference);
    names.insert(names.begin(), "reference");
  }
  response_figure(u.t(), responses, names, output, dir / "responses.csv", dir / "tip.svg");
  figures.push_back({"tip.svg",
                     fmt::format("{} under the excitation: the models against the reference "
                                 "(thesis Figs. 3.8, 3.11, 3.14)",
                                 output),
                     "comparison"});
  return result;
}

// The disturbance of the closed-loop runs: the case's, or else the excitation at its input.
TimeSeries loop_disturbance(const Case& c, const std::optional<TimeSeries>& u) {
  if (c.disturbance) return disturbance_series(*c.disturbance);
  const Index column = u->channel(c.excitation->input);
  return TimeSeries(u->t(), u->values().col(column), std::vector<std::string>{c.excitation->input});
}

void control_stages(const Case& c, const Plant& plant, const std::optional<TimeSeries>& u,
                    const fs::path& dir, Progress& progress, json& results, Figures& figures) {
  progress.stage("controller design and verification on the full model");
  const TimeSeries d = loop_disturbance(c, u);
  write_csv(dir / "disturbance.csv", d);
  const Vector f = evaluation_frequencies(c.vibration, plant.modes);
  ControlStage control =
      controller_stage(c, plant.modes, plant.specs, plant.full.sys, d, f, dir, figures);
  results["controller"] = std::move(control.results);
  progress.stage("vibration evaluation (transmissibility, PSD)");
  results["vibration"] = vibration_stage(
      control.loops, d,
      disturbance_info(c.disturbance, plant.specs, d.names().front(), c.controller->output),
      c.vibration, f, dir, figures);
  if (c.hardware) {
    progress.stage("sampled loop with the actuators, sensor and delay");
    results["hardware"] =
        hardware_stage(c, plant.modes, plant.specs, plant.full.sys, control.loops, d, dir, figures);
  }
}

// A fresh sibling directory of `out` for the run.
fs::path work_directory(const fs::path& out) {
  require<FileError>(!fs::exists(out) || fs::is_directory(out),
                     "{}: exists and is not a directory (the output directory)", out.string());
  const fs::path parent = fs::absolute(out).parent_path();
  require<FileError>(fs::is_directory(parent), "{}: the parent directory {} does not exist",
                     out.string(), parent.string());
  std::random_device device;
  const fs::path dir = parent / fmt::format(".{}.tmp-{:08x}", out.filename().string(), device());
  std::error_code ec;
  fs::create_directory(dir, ec);
  require<FileError>(!ec, "{}: cannot write into {}: {}", out.string(), parent.string(),
                     ec.message());
  return dir;
}

// Moves the finished run into place (replacing an earlier run in `out`).
void commit_directory(const fs::path& dir, const fs::path& out) {
  if (fs::exists(out)) fs::remove_all(out);
  fs::rename(dir, out);
}

int stage_count(const Case& c) {
  return 2 + int(c.reduction.has_value()) + int(c.excitation.has_value()) +
         2 * int(c.controller.has_value()) + int(c.hardware.has_value());
}

void run_stages(const Case& c, const fs::path& dir, Progress& progress) {
  progress.stage("model and modal state space");
  const Plant plant = build_plant(c);
  const StateSpace& full = plant.full.sys;
  write_model(full, dir / "full.mat");
  Figures figures;
  mode_shape_figure(plant.modes, kModeShapes, dir / "mode_shapes.csv", dir / "mode_shapes.svg");
  figures.push_back({"mode_shapes.svg",
                     fmt::format("the first {} mode shapes at the master DOFs (rows of the modal "
                                 "matrix)",
                                 std::min(kModeShapes, plant.modes.modes())),
                     "model"});
  json results{{"title", c.title},
               {"case_file", c.file},
               {"model",
                {{"source", c.model.source},
                 {"modes", plant.modes.modes()},
                 {"states", full.nx()},
                 {"rigid_modes", plant.full.rigid_modes},
                 {"frequencies_hz", json_vector(plant.modes.frequencies_hz())},
                 {"inputs", full.input_names()},
                 {"outputs", full.output_names()}}}};
  std::vector<std::pair<std::string, StateSpace>> models{{"full", full}};
  if (c.reduction) {
    progress.stage("model reduction");
    results["reduction"] = reduction_stage(c, full, dir, models, figures);
  }
  std::optional<TimeSeries> u;
  if (c.excitation) {
    progress.stage(c.reference ? "comparison with the Newmark reference" : "simulation");
    u = excitation_series(*c.excitation, full);
    write_csv(dir / "excitation.csv", *u);
    results["comparison"] = comparison_stage(c, plant, *u, models, dir, figures);
  }
  if (c.controller) control_stages(c, plant, u, dir, progress, results, figures);
  progress.stage("report");
  write_report(std::move(results), figures, dir);
}

void run(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Case c = read_case(options.case_file);
  const fs::path out = options.output;
  const fs::path dir = work_directory(out);
  Progress progress(stage_count(c));
  try {
    run_stages(c, dir, progress);
    commit_directory(dir, out);
  } catch (const Error& e) {
    fs::remove_all(dir);
    throw FileError(fmt::format("{}: {}: {}", c.file, progress.current(), e.what()));
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(stderr, "run: done in {:.1f} s\n", seconds);
  fmt::print("{}\n", (out / "report.html").string());
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand(
      "run", "run a case file end to end and write the report (docs/case-file.md)");
  command->add_option("CASE", options->case_file, "case file (.yaml)")->required();
  command->add_option("-o,--output", options->output, "output directory (replaced)")->required();
  command->callback([options] { run(*options); });
}

}  // namespace quell::cli
