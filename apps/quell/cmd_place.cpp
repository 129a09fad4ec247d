// quell place SYS --poles P1,P2,...: state-feedback gain K with eig(A − BK) = the poles (SLICOT
// SB01BD).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "quell/control/place.hpp"
#include "quell/control/pole_list.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/model_file.hpp"

namespace quell::cli {
namespace {

struct PlaceOptions {
  std::string model;
  std::string poles;
  std::string output;
  bool json = false;
};

void run_place(const PlaceOptions& options) {
  const StateSpace sys = read_model(options.model);
  const PlaceResult r = place(sys, parse_pole_list(options.poles));
  if (!options.output.empty()) write_matrices(options.output, {{"K", r.K}});
  if (options.json)
    return print_json({{"K", json_matrix(r.K)},
                       {"poles", json_complex(r.poles)},
                       {"ill_conditioned_steps", r.ill_conditioned_steps}});
  for (Eigen::Index i = 0; i < r.K.rows(); ++i) {
    for (Eigen::Index j = 0; j < r.K.cols(); ++j) fmt::print("{}{:.17g}", j ? " " : "", r.K(i, j));
    fmt::print("\n");
  }
  if (r.ill_conditioned_steps > 0)
    fmt::print(stderr,
               "quell: warning: {} placement steps had |K| > 100 |A|/|B|: the poles are sensitive "
               "to K\n",
               r.ill_conditioned_steps);
}

}  // namespace

void add_place_command(CLI::App& app) {
  auto options = std::make_shared<PlaceOptions>();
  CLI::App* command = app.add_subcommand("place", "pole placement by state feedback, u = -K x");
  add_model_argument(*command, options->model);
  command
      ->add_option("--poles", options->poles,
                   "closed-loop poles, comma separated (-1,-2,-0.5+3i,-0.5-3i), one per state")
      ->required();
  command->add_option("-o,--output", options->output, "write K (.mat or .json)");
  command->add_flag(
      "--json", options->json,
      "print {\"K\": [[...]], \"poles\": [[re, im], ...], \"ill_conditioned_steps\"}");
  command->callback([options] { run_place(*options); });
}

}  // namespace quell::cli
