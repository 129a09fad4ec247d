// quell margin / allmargin / diskmargin SYS: classical and disk-based stability margins of the
// negative feedback loop feedback(L, I) with open loop L = SYS (MATLAB's names and fields).
#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "commands.hpp"
#include "quell/analysis/allmargin.hpp"
#include "quell/analysis/diskmargin.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"

namespace quell::cli {

nlohmann::json disk_json(const DiskMargin& d) {
  return {{"DiskMargin", json_number(d.alpha)},
          {"GainMargin", {json_number(d.gain_margin[0]), json_number(d.gain_margin[1])}},
          {"PhaseMargin", {json_number(-d.phase_margin_deg), json_number(d.phase_margin_deg)}},
          {"Frequency", json_number(d.frequency)},
          {"LowerBound", json_number(d.alpha)},
          {"Exact", !d.lower_bound}};
}

namespace {

struct MarginOptions {
  std::string model;
  double skew = 0.0;
  bool json = false;
};

double to_db(double gain) { return 20.0 * std::log10(gain); }

// MATLAB's DelayMargin: seconds for a continuous loop, samples (delay/Ts) for a discrete one.
Vector matlab_delay(const StabilityMargins& m, double Ts) {
  return Ts > 0.0 ? Vector(m.delay_margin / Ts) : m.delay_margin;
}

nlohmann::json allmargin_json(const StabilityMargins& m, double Ts) {
  return {{"GainMargin", json_vector(m.gain_margin)},
          {"GMFrequency", json_vector(m.gm_frequency)},
          {"PhaseMargin", json_vector(m.phase_margin_deg)},
          {"PMFrequency", json_vector(m.pm_frequency)},
          {"DelayMargin", json_vector(matlab_delay(m, Ts))},
          {"DMFrequency", json_vector(m.pm_frequency)},
          {"Stable", m.stable}};
}

void print_allmargin(const StabilityMargins& m, double Ts) {
  for (Eigen::Index i = 0; i < m.gain_margin.size(); ++i)
    fmt::print("gain margin   {:.6g} ({:+.4g} dB) at {:.6g} rad/s\n", m.gain_margin[i],
               to_db(m.gain_margin[i]), m.gm_frequency[i]);
  const Vector delay = matlab_delay(m, Ts);
  for (Eigen::Index i = 0; i < m.phase_margin_deg.size(); ++i)
    fmt::print("phase margin  {:.6g} deg at {:.6g} rad/s, delay margin {:.6g} {}\n",
               m.phase_margin_deg[i], m.pm_frequency[i], delay[i], Ts > 0.0 ? "samples" : "s");
  fmt::print("closed loop   {}\n", m.stable ? "stable" : "unstable");
}

void run_allmargin(const MarginOptions& options) {
  const StateSpace L = read_model(options.model);
  if (L.nu() == 1 && L.ny() == 1) {
    const StabilityMargins m = allmargin(L);
    if (options.json) return print_json(allmargin_json(m, L.Ts()));
    return print_allmargin(m, L.Ts());
  }
  const std::vector<StabilityMargins> loops = loop_at_a_time_margins(L);
  nlohmann::json channels = nlohmann::json::array();
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (options.json) {
      channels.push_back(allmargin_json(loops[i], L.Ts()));
      continue;
    }
    fmt::print("channel {} ({} -> {}), the other loops closed:\n", i + 1, L.input_names()[i],
               L.output_names()[i]);
    print_allmargin(loops[i], L.Ts());
  }
  if (options.json) print_json({{"channels", channels}});
}

void run_margin(const MarginOptions& options) {
  const StateSpace L = read_model(options.model);
  const Margin m = margin(L);
  const double delay = L.is_discrete() ? m.delay_margin / L.Ts() : m.delay_margin;
  if (options.json)
    return print_json({{"Gm", json_number(m.gain_margin)},
                       {"Pm", json_number(m.phase_margin_deg)},
                       {"Wcg", json_number(m.gm_frequency)},
                       {"Wcp", json_number(m.pm_frequency)},
                       {"DelayMargin", json_number(delay)},
                       {"Stable", m.stable}});
  fmt::print("Gm {:.6g} ({:+.4g} dB) at Wcg {:.6g} rad/s\n", m.gain_margin, to_db(m.gain_margin),
             m.gm_frequency);
  fmt::print("Pm {:.6g} deg at Wcp {:.6g} rad/s\n", m.phase_margin_deg, m.pm_frequency);
  fmt::print("delay margin {:.6g} {}, closed loop {}\n", delay, L.is_discrete() ? "samples" : "s",
             m.stable ? "stable" : "unstable");
}

void print_disk(const char* what, const DiskMargin& d) {
  fmt::print(
      "{}: disk margin {:.6g}{} at {:.6g} rad/s, gain [{:.6g}, {:.6g}], phase +-{:.6g} deg\n", what,
      d.alpha, d.lower_bound ? " (lower bound)" : "", d.frequency, d.gain_margin[0],
      d.gain_margin[1], d.phase_margin_deg);
}

void run_diskmargin(const MarginOptions& options) {
  const StateSpace L = read_model(options.model);
  const DiskMarginOptions disk{.skew = options.skew};
  const std::vector<DiskMargin> loops = loop_at_a_time_disk_margins(L, disk);
  if (L.nu() == 1) {
    if (options.json) return print_json(disk_json(loops.front()));
    return print_disk("loop", loops.front());
  }
  const DiskMargin multi = multiloop_disk_margin(L, disk);
  if (options.json) {
    nlohmann::json channels = nlohmann::json::array();
    for (const DiskMargin& d : loops) channels.push_back(disk_json(d));
    return print_json({{"channels", channels}, {"multiloop", disk_json(multi)}});
  }
  for (std::size_t i = 0; i < loops.size(); ++i)
    print_disk(fmt::format("channel {} ({})", i + 1, L.input_names()[i]).c_str(), loops[i]);
  print_disk("all channels at once", multi);
}

CLI::App* add_margin_subcommand(CLI::App& app, const char* name, const char* description,
                                const std::shared_ptr<MarginOptions>& options,
                                const char* json_help) {
  CLI::App* command = app.add_subcommand(name, description);
  add_model_argument(*command, options->model)->description("open-loop model L (.mat or .json)");
  command->add_flag("--json", options->json, json_help);
  return command;
}

}  // namespace

void add_margin_commands(CLI::App& app) {
  auto margin_options = std::make_shared<MarginOptions>();
  add_margin_subcommand(app, "margin", "smallest gain, phase and delay margins of a SISO loop",
                        margin_options, "print {Gm, Pm, Wcg, Wcp, DelayMargin, Stable}")
      ->callback([margin_options] { run_margin(*margin_options); });
  auto all_options = std::make_shared<MarginOptions>();
  add_margin_subcommand(
      app, "allmargin", "gain, phase and delay margins at every crossover (MIMO: loop at a time)",
      all_options, "print MATLAB's allmargin fields (MIMO: {\"channels\": [...]})")
      ->callback([all_options] { run_allmargin(*all_options); });
  auto disk_options = std::make_shared<MarginOptions>();
  CLI::App* disk = add_margin_subcommand(
      app, "diskmargin", "disk-based gain and phase margins (MIMO: loop at a time and multi-loop)",
      disk_options, "print {DiskMargin, GainMargin, PhaseMargin, Frequency, ...}");
  disk->add_option("--skew", disk_options->skew,
                   "skew sigma in [-1, 1]: 0 balanced (S - T)/2, 1 sensitivity S, -1 T")
      ->capture_default_str();
  disk->callback([disk_options] { run_diskmargin(*disk_options); });
}

}  // namespace quell::cli
