// quell schedule STRUCTURE.yaml --poses q2=0:30:90deg --inputs SPEC... --outputs SPEC...: a
// gain-scheduled LQG controller over one pose variable (docs/schedule.md) — the point designs on
// one consistent modal basis, the scheduled controller interpolated between them, and its
// frozen-pose closed loops on the plant at the grid values and between them.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <memory>

#include "commands.hpp"
#include "plant_source.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/schedule/aligned_modal_plants.hpp"
#include "quell/schedule/frozen_pose_stability.hpp"
#include "quell/schedule/schedule_lqg.hpp"

namespace quell::cli {
namespace {

struct ScheduleOptions {
  PlantSource plant;
  std::string poses;
  Eigen::Index design_modes = 6;
  std::vector<double> q_output{1.0};
  double r = 1.0, qn = 1.0, rn = 1e-10;
  int between = 9;
  bool json = false;
};

// One weight per output, or one for all.
Matrix output_weight(const std::vector<double>& q, std::size_t outputs) {
  require(q.size() == 1 || q.size() == outputs,
          "--q-output: expected 1 weight or one per output ({}), got {}", outputs, q.size());
  Vector d(static_cast<Eigen::Index>(outputs));
  for (std::size_t k = 0; k < outputs; ++k) d(Eigen::Index(k)) = q.size() == 1 ? q[0] : q[k];
  return d.asDiagonal();
}

fem::Pose with_value(fem::Pose pose, const std::string& variable, double value) {
  pose.values[variable] = value;
  return pose;
}

void run_schedule(const ScheduleOptions& options) {
  require(is_structure(options.plant), "{}: quell schedule needs a structure (.yaml)",
          options.plant.source);
  const PlantSpecs specs = plant_specs(options.plant);
  study::ModelSpec drawn = options.plant;
  drawn.pose.clear();
  const fem::Structure structure = model_structure(drawn);
  const fem::Pose base =
      options.plant.pose.empty() ? fem::Pose{} : fem::parse_pose(structure, options.plant.pose);
  const std::vector<fem::Pose> poses = fem::parse_pose_sweep(structure, options.poses, base);
  const std::string variable = options.poses.substr(0, options.poses.find('='));
  const ModalDamping damping = modal_damping(options.plant);
  std::vector<double> grid;
  std::vector<StateSpace> plants;
  for (AlignedModalPlant& p : aligned_modal_plants(structure, poses, specs.inputs, specs.outputs,
                                                   damping, {.modes = options.design_modes})) {
    grid.push_back(p.pose.values.at(variable));
    plants.push_back(std::move(p.sys));
  }
  const Eigen::Index m = plants.front().nu(), p = plants.front().ny();
  const ScheduledController schedule =
      schedule_lqg(variable, grid, plants,
                   {.Qy = output_weight(options.q_output, std::size_t(p)),
                    .R = options.r * Matrix::Identity(m, m),
                    .Qn = options.qn * Matrix::Identity(m, m),
                    .Rn = options.rn * Matrix::Identity(p, p)});
  // the plant at a frozen pose as `quell ss --pose` builds it (--modes, 20 by default)
  Eigen::Index check_modes = 0;
  const FrozenStability frozen = frozen_pose_stability(
      schedule,
      [&](double value) {
        const fem::FeModel fe =
            fem::assemble(fem::structure_at_pose(structure, with_value(base, variable, value)));
        const ModalModel modes = structure_modes(fe, options.plant, specs);
        check_modes = modes.modes();
        return modal_state_space(modes, specs.inputs, specs.outputs, damping).sys;
      },
      options.between);
  const auto& joint =
      *std::find_if(structure.joint_variables.begin(), structure.joint_variables.end(),
                    [&](const fem::JointVariable& v) { return v.name == variable; });
  const auto shown = [&](double value) { return fem::format_joint_value(joint.type, value); };
  if (options.json) {
    nlohmann::json loops = nlohmann::json::array();
    for (const FrozenLoop& loop : frozen.loops)
      loops.push_back({{"value", loop.value},
                       {"grid_point", loop.grid_point},
                       {"stable", loop.stable},
                       {"worst_pole_margin", loop.worst_pole_margin}});
    return print_json(
        {{"variable", variable},
         {"grid", grid},
         {"controller_states", plants.front().nx()},
         {"check_modes", check_modes},
         {"stable", frozen.stable},
         {"worst",
          {{"value", frozen.worst.value}, {"worst_pole_margin", frozen.worst.worst_pole_margin}}},
         {"loops", loops}});
  }
  std::vector<std::string> values;
  for (const double value : grid) values.push_back(shown(value));
  fmt::print("schedule {}: {} LQG designs of {} states at {}\n", variable, grid.size(),
             plants.front().nx(), fmt::join(values, ", "));
  fmt::print("frozen loops on the {}-mode plant: {} poses, {}; worst max Re = {:.6g} at {} = {}\n",
             check_modes, frozen.loops.size(), frozen.stable ? "all stable" : "NOT all stable",
             frozen.worst.worst_pole_margin, variable, shown(frozen.worst.value));
}

}  // namespace

void add_schedule_command(CLI::App& app) {
  auto options = std::make_shared<ScheduleOptions>();
  CLI::App* command = app.add_subcommand(
      "schedule", "gain-scheduled LQG over a pose variable, its frozen-pose stability");
  add_plant_source_options(*command, options->plant);
  command
      ->add_option("--poses", options->poses, "the grid NAME=START:STEP:STOP, e.g. q2=0:30:90deg")
      ->required();
  command
      ->add_option("--design-modes", options->design_modes,
                   "modes of the design plant (rigid included)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--q-output", options->q_output, "output weights (one, or one per output)")
      ->delimiter(',');
  command->add_option("--r", options->r, "control weight (times I)")->capture_default_str();
  command->add_option("--qn", options->qn, "process noise on the controls (times I)")
      ->capture_default_str();
  command->add_option("--rn", options->rn, "measurement noise (times I)")->capture_default_str();
  command->add_option("--between", options->between, "frozen loops checked inside each interval")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--json", options->json, "print the result as one JSON object");
  command->callback([options] { run_schedule(*options); });
}

}  // namespace quell::cli
