// quell musyn: μ-synthesis by D–K iteration of a generalized plant P with inputs [w; d; u] and
// outputs [z; e; y] for a block structure of Δ (MATLAB mussv notation) closing [w; d] = Δ [z; e]
// (quell::musyn, MATLAB musyn).
#include <fmt/format.h>

#include <memory>
#include <vector>

#include "commands.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/robust/musyn.hpp"

namespace quell::cli {
namespace {

struct MusynCliOptions {
  std::string plant, blocks, output;
  Eigen::Index nmeas = 0, ncon = 0;
  MusynOptions musyn;
  std::vector<double> w;
  bool json = false;
};

nlohmann::json json_history(const std::vector<MusynIteration>& history) {
  nlohmann::json out = nlohmann::json::array();
  for (const MusynIteration& it : history)
    out.push_back({{"gamma", json_number(it.gamma)},
                   {"peak_mu", json_number(it.peak_mu)},
                   {"peak_frequency", json_number(it.peak_frequency)},
                   {"controller_states", it.controller_states}});
  return out;
}

void run_musyn(const MusynCliOptions& o) {
  const StateSpace P = read_model(o.plant);
  MusynOptions options = o.musyn;
  options.frequencies = Eigen::Map<const Vector>(o.w.data(), Eigen::Index(o.w.size()));
  const MusynResult r = musyn(P, parse_block_structure(o.blocks), o.nmeas, o.ncon, options);
  if (!o.output.empty()) write_model(r.K, o.output);
  if (o.json)
    return print_json({{"gamma", json_number(r.gamma)},
                       {"peak_mu", json_number(r.peak_mu)},
                       {"best", r.best},
                       {"stop", to_string(r.stop)},
                       {"stop_message", r.stop_message},
                       {"controller_states", r.K.nx()},
                       {"history", json_history(r.history)},
                       {"w", json_vector(r.frequency)},
                       {"mu_upper", json_vector(r.mu_upper)}});
  for (std::size_t k = 0; k < r.history.size(); ++k)
    fmt::print("iteration {}: gamma = {:.6g}, peak mu = {:.6g} at {:.6g} rad/s\n", k,
               r.history[k].gamma, r.history[k].peak_mu, r.history[k].peak_frequency);
  fmt::print("controller of iteration {} ({} states), peak mu {:.6g}; stop: {}{}\n", r.best,
             r.K.nx(), r.peak_mu, to_string(r.stop),
             r.stop_message.empty() ? "" : " (" + r.stop_message + ")");
}

}  // namespace

void add_musyn_command(CLI::App& app) {
  auto o = std::make_shared<MusynCliOptions>();
  CLI::App* command = app.add_subcommand(
      "musyn",
      "mu-synthesis by D-K iteration (MATLAB musyn): P has inputs [w; d; u], outputs [z; e; y]; "
      "the block structure closes [w; d] = Delta [z; e]");
  add_model_argument(*command, o->plant);
  command
      ->add_option("--blocks", o->blocks,
                   "block structure of Delta, MATLAB mussv rows 'n,m' (full n×m), 'n,0' "
                   "(repeated complex), '-n,0' (repeated real) separated by ';'")
      ->required();
  command->add_option("--nmeas", o->nmeas, "number of measurements (last outputs of P)")
      ->required();
  command->add_option("--ncon", o->ncon, "number of controls (last inputs of P)")->required();
  command->add_option("--order", o->musyn.order, "order of each fitted D scale")
      ->capture_default_str();
  command->add_option("--max-iterations", o->musyn.max_iterations, "K steps in all")
      ->capture_default_str();
  command
      ->add_option("--tolerance", o->musyn.tolerance,
                   "go on while the peak of mu falls by more than this (relative)")
      ->capture_default_str();
  command
      ->add_option("--w", o->w,
                   "frequencies of mu and the D fits, rad/s, ascending (W1,W2,...); default: "
                   "100 points from a decade below P's slowest flexible mode to a decade "
                   "above its fastest pole")
      ->delimiter(',');
  command->add_option("-o,--output", o->output, "write the controller model K (.mat or .json)");
  command->add_flag("--json", o->json,
                    "print {\"gamma\", \"peak_mu\", \"best\", \"stop\", \"stop_message\", "
                    "\"controller_states\", \"history\": [{\"gamma\", \"peak_mu\", "
                    "\"peak_frequency\", \"controller_states\"}], \"w\", \"mu_upper\"}");
  command->callback([o] { run_musyn(*o); });
}

}  // namespace quell::cli
