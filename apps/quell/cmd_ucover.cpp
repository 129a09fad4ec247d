// quell ucover: the cover of a set of plants about a nominal by a full complex block with a
// scalar weight W(s), additive or multiplicative (quell::ucover, MATLAB ucover).
#include <fmt/format.h>

#include <memory>
#include <vector>

#include "commands.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/robust/ucover.hpp"

namespace quell::cli {
namespace {

struct UcoverCliOptions {
  std::string nominal, kind = "additive", output;
  std::vector<std::string> members;
  int order = UcoverOptions{}.order;
  std::vector<double> w;
  bool json = false;
};

void run_ucover(const UcoverCliOptions& o) {
  const StateSpace nominal = read_model(o.nominal);
  std::vector<StateSpace> members;
  for (const std::string& path : o.members) members.push_back(read_model(path));
  const UncertaintyCover c =
      ucover(nominal, members,
             {.kind = parse_cover_kind(o.kind),
              .order = o.order,
              .frequencies = Eigen::Map<const Vector>(o.w.data(), Eigen::Index(o.w.size()))});
  if (!o.output.empty()) write_model(c.W, o.output);
  if (o.json)
    return print_json({{"kind", to_string(c.kind)},
                       {"order", c.W.nx()},
                       {"w", json_vector(c.frequency)},
                       {"envelope", json_vector(c.envelope)},
                       {"weight", json_vector(c.weight)},
                       {"min_ratio", json_number(c.min_ratio)},
                       {"worst_member", c.worst_member},
                       {"worst_frequency", json_number(c.worst_frequency)}});
  fmt::print(
      "{} cover of {} members: W of order {}, peak error {:.6g}, |W| >= error at {} "
      "frequencies (min ratio {:.6g}, touching {} at {:.6g} rad/s)\n",
      to_string(c.kind), members.size(), c.W.nx(), c.envelope.maxCoeff(), c.frequency.size(),
      c.min_ratio, o.members[std::size_t(c.worst_member)], c.worst_frequency);
}

}  // namespace

void add_ucover_command(CLI::App& app) {
  auto o = std::make_shared<UcoverCliOptions>();
  CLI::App* command = app.add_subcommand(
      "ucover",
      "cover of the member plants about a nominal by a full complex block with a scalar weight "
      "W(s) (MATLAB ucover): additive G = G0 + W Delta, input G = G0 (I + W Delta), output G = "
      "(I + W Delta) G0");
  command->add_option("nominal", o->nominal, "the nominal model G0 (.mat or .json)")->required();
  command->add_option("members", o->members, "the plants to cover (.mat or .json)")->required();
  command->add_option("--kind", o->kind, "additive, input or output")->capture_default_str();
  command->add_option("--order", o->order, "order of W (stable, minimum phase, SLICOT SB10YD)")
      ->capture_default_str();
  command
      ->add_option("--w", o->w,
                   "frequencies of the envelope and the fit, rad/s, ascending (W1,W2,...); "
                   "default: 200 points from a decade below the plants' slowest flexible mode "
                   "to a decade above their fastest pole, with each resonance's half-power band")
      ->delimiter(',');
  command->add_option("-o,--output", o->output, "write the weight W (.mat or .json)");
  command->add_flag("--json", o->json,
                    "print {\"kind\", \"order\", \"w\", \"envelope\", \"weight\", \"min_ratio\", "
                    "\"worst_member\" (0-based), \"worst_frequency\"}");
  command->callback([o] { run_ucover(*o); });
}

}  // namespace quell::cli
