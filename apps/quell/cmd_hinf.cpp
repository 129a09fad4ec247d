// quell augw G --ws ... --wu ... [--wt ...] -o P: the mixed-sensitivity generalized plant (MATLAB
// augw; the disturbance form when G has an input group "disturbance" or --disturbance names
// inputs). quell hinfsyn P --nmeas m --ncon c: the H∞ controller (MATLAB conventions) with γ,
// the closed-loop norm and poles on the unshifted plant (continuous or discrete P; --gamma for one
// suboptimal solve at a fixed level). quell mixsyn G ...: both in one. quell h2syn P --nmeas m
// --ncon c: the H2-optimal controller (MATLAB h2syn) and the closed loop's H2 norm.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "quell/control/h2syn.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/weight_text.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"

namespace quell::cli {
namespace {

struct WeightOptions {
  std::string ws, wu, wt;
  std::vector<std::string> disturbances;
  double noise = 0.0;
};

struct SynthesisOptions {
  Eigen::Index nmeas = 0, ncon = 0;
  HinfOptions hinf;
  std::string output;
  bool json = false;
};

// A weight option: empty (no weight), a model file, or the text of parse_weight (a gain or
// "dc,wc,hf").
std::optional<StateSpace> weight_of(const char* option, const std::string& text) {
  if (text.empty()) return std::nullopt;
  if (std::filesystem::exists(text)) return read_model(text);
  return parse_weight(option, text);
}

AugwOptions augw_options(const WeightOptions& w, const StateSpace& G) {
  AugwOptions options{.sensor_noise = w.noise};
  for (const std::string& name : w.disturbances)
    options.disturbance_inputs.push_back(G.input_index(name));
  return options;
}

StateSpace generalized_plant(const StateSpace& G, const WeightOptions& w) {
  return augw(G, weight_of("--ws", w.ws), weight_of("--wu", w.wu), weight_of("--wt", w.wt),
              augw_options(w, G));
}

void report(const HinfResult& r, const SynthesisOptions& s, const char* command) {
  if (!s.output.empty()) write_model(r.K, s.output);
  if (s.json) {
    nlohmann::json warnings = nlohmann::json::array();
    for (const std::string& w : r.warnings) warnings.push_back(w);
    return print_json({{"gamma", json_number(r.gamma)},
                       {"closed_loop_hinf", json_number(r.closed_loop_hinf)},
                       {"closed_loop_poles", json_complex(r.closed_loop_poles)},
                       {"shift_used", json_number(r.shift_used)},
                       {"iterations", r.iterations},
                       {"controller_states", r.K.nx()},
                       {"warnings", warnings}});
  }
  for (const std::string& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
  fmt::print(stderr, "{}: gamma {:.6g}, closed-loop H-infinity norm {}, shift {:.3g}\n", command,
             r.gamma,
             r.closed_loop_hinf ? fmt::format("{:.6g}", *r.closed_loop_hinf) : std::string("-"),
             r.shift_used);
}

void add_weight_options(CLI::App& command, WeightOptions& w) {
  command.add_option("--ws", w.ws,
                     "performance weight on e (tracking) or y: gain, dc,wc,hf or file");
  command.add_option("--wu", w.wu, "control-effort weight (per actuator): gain, dc,wc,hf or file");
  command.add_option("--wt", w.wt, "complementary weight on y: gain, dc,wc,hf or file");
  command.add_option("--disturbance", w.disturbances,
                     "disturbance inputs by name (default: the input group 'disturbance')");
  command.add_option("--noise", w.noise, "sensor-noise gain added to the measurement (default 0)");
}

void add_synthesis_options(CLI::App& command, SynthesisOptions& s) {
  command.add_option("--gamma-tol", s.hinf.gamma_tol, "relative width of the final γ bracket");
  command.add_option("--gamma-min", s.hinf.gamma_min, "lower end of the γ bracket (0: automatic)");
  command.add_option("--gamma-max", s.hinf.gamma_max, "upper end of the γ bracket (0: automatic)");
  command.add_option("--gamma", s.hinf.gamma,
                     "fixed γ: one suboptimal solve at this level, no bisection (as "
                     "--gamma-min = --gamma-max)");
  command.add_option("--shift", s.hinf.shift,
                     "design on A + shift·I (-1: automatic for poles on the axis, 0: none)");
  command.add_option("-o,--output", s.output, "write the controller model K (.mat or .json)");
  command.add_flag("--json", s.json,
                   "print {\"gamma\", \"closed_loop_hinf\", \"closed_loop_poles\", "
                   "\"shift_used\", ...}");
}

void add_augw_command(CLI::App& app) {
  auto model = std::make_shared<std::string>();
  auto weights = std::make_shared<WeightOptions>();
  auto output = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "augw", "mixed-sensitivity generalized plant P = [Ws e; Wu u; Wt y; measured] (MATLAB augw)");
  add_model_argument(*command, *model);
  add_weight_options(*command, *weights);
  command->add_option("-o,--output", *output, "write P (.mat or .json)")->required();
  command->callback([model, weights, output] {
    const StateSpace P = generalized_plant(read_model(*model), *weights);
    write_model(P, *output);
    fmt::print(stderr, "augw: P has {} states, {} inputs ({} controls), {} outputs\n", P.nx(),
               P.nu(), P.input_group("control").size(), P.ny());
  });
}

void add_hinfsyn_command(CLI::App& app) {
  auto model = std::make_shared<std::string>();
  auto s = std::make_shared<SynthesisOptions>();
  CLI::App* command = app.add_subcommand(
      "hinfsyn",
      "H-infinity controller u = K y for P: the last ncon inputs are u, the last "
      "nmeas outputs y (MATLAB hinfsyn)");
  add_model_argument(*command, *model);
  command->add_option("--nmeas", s->nmeas, "number of measurements (last outputs of P)")
      ->required();
  command->add_option("--ncon", s->ncon, "number of controls (last inputs of P)")->required();
  add_synthesis_options(*command, *s);
  command->callback([model, s] {
    report(hinfsyn(read_model(*model), s->nmeas, s->ncon, s->hinf), *s, "hinfsyn");
  });
}

void add_mixsyn_command(CLI::App& app) {
  auto model = std::make_shared<std::string>();
  auto weights = std::make_shared<WeightOptions>();
  auto s = std::make_shared<SynthesisOptions>();
  CLI::App* command = app.add_subcommand(
      "mixsyn", "mixed-sensitivity H-infinity controller: augw + hinfsyn (MATLAB mixsyn)");
  add_model_argument(*command, *model);
  add_weight_options(*command, *weights);
  add_synthesis_options(*command, *s);
  command->callback([model, weights, s] {
    const StateSpace G = read_model(*model);
    report(mixsyn(G, weight_of("--ws", weights->ws), weight_of("--wu", weights->wu),
                  weight_of("--wt", weights->wt), augw_options(*weights, G), s->hinf),
           *s, "mixsyn");
  });
}

void add_h2syn_command(CLI::App& app) {
  struct H2Options {
    std::string model, output;
    Eigen::Index nmeas = 0, ncon = 0;
    bool json = false;
  };
  auto o = std::make_shared<H2Options>();
  CLI::App* command = app.add_subcommand(
      "h2syn",
      "H2-optimal controller u = K y for P: the last ncon inputs are u, the last nmeas outputs y "
      "(MATLAB h2syn)");
  add_model_argument(*command, o->model);
  command->add_option("--nmeas", o->nmeas, "number of measurements (last outputs of P)")
      ->required();
  command->add_option("--ncon", o->ncon, "number of controls (last inputs of P)")->required();
  command->add_option("-o,--output", o->output, "write the controller model K (.mat or .json)");
  command->add_flag("--json", o->json,
                    "print {\"closed_loop_h2\", \"closed_loop_poles\", \"controller_states\"}");
  command->callback([o] {
    const H2Result r = h2syn(read_model(o->model), o->nmeas, o->ncon);
    if (!o->output.empty()) write_model(r.K, o->output);
    if (o->json)
      return print_json({{"closed_loop_h2", json_number(r.closed_loop_h2)},
                         {"closed_loop_poles", json_complex(r.closed_loop_poles)},
                         {"controller_states", r.K.nx()}});
    fmt::print(stderr, "h2syn: closed-loop H2 norm {:.6g}\n", r.closed_loop_h2);
  });
}

}  // namespace

void add_hinf_commands(CLI::App& app) {
  add_augw_command(app);
  add_hinfsyn_command(app);
  add_mixsyn_command(app);
  add_h2syn_command(app);
}

}  // namespace quell::cli
