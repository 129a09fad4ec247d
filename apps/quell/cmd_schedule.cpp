// quell schedule STRUCTURE.yaml --poses q2=0:30:90deg [--poses q3=…] --inputs SPEC... --outputs
// SPEC...: a gain-scheduled LQG controller over one or more pose variables on a rectangular grid
// (docs/schedule.md) — the point designs on one consistent modal basis, the scheduled controller
// interpolated between them, its frozen-pose closed loops on the plant at the grid points and
// between them in every direction (exit 1 when one is unstable), and (--move-time, one variable)
// the arm moving across the grid under ISO 8608 terrain at its base, scheduled against the design
// at the start.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "plant_source.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/io/json_value.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/schedule/aligned_modal_plants.hpp"
#include "quell/schedule/frozen_disk_margins.hpp"
#include "quell/schedule/frozen_pose_stability.hpp"
#include "quell/schedule/moving_loop.hpp"
#include "quell/schedule/schedule_file.hpp"
#include "quell/schedule/schedule_lqg.hpp"
#include "quell/vibration/iso8608.hpp"

namespace quell::cli {
namespace {

struct ScheduleOptions {
  PlantSource plant;
  std::vector<std::string> poses;  // one NAME=START:STEP:STOP per scheduling variable
  Eigen::Index design_modes = 6;
  std::vector<double> q_output{1.0};
  double r = 1.0, qn = 1.0, rn = 1e-10;
  int between = 9;
  // the moving arm (--move-time > 0)
  double move_time = 0.0;
  std::string terrain_input = "base(uy)";
  std::string road_class = "C";
  double speed = 10.0, dt = 1e-4, settle = 0.5;
  std::uint64_t seed = default_excitation_seed;
  bool margins = false;  // the disk margins at the grid points
  bool json = false;
  std::string output;  // -o: the schedule file (docs/schedule.md "The schedule file")
};

// The structure, the grid and the specs of a schedule.
struct ScheduleProblem {
  fem::Structure structure;
  fem::Pose base;  // --pose: the other joint variables
  ScheduleGrid grid;
  PlantSpecs specs;
  ModalDamping damping;

  fem::Pose at(const std::vector<double>& values) const {
    fem::Pose pose = base;
    for (std::size_t k = 0; k < values.size(); ++k) pose.values[grid.variables[k]] = values[k];
    return pose;
  }
  // "30 deg" of variable k
  std::string shown(std::size_t k, double value) const {
    const auto& v =
        *std::find_if(structure.joint_variables.begin(), structure.joint_variables.end(),
                      [&](const fem::JointVariable& j) { return j.name == grid.variables[k]; });
    return fem::format_joint_value(v.type, value);
  }
  // "q2 = 30 deg, q3 = 45 deg"
  std::string shown(const std::vector<double>& values) const {
    std::vector<std::string> items;
    for (std::size_t k = 0; k < values.size(); ++k)
      items.push_back(fmt::format("{} = {}", grid.variables[k], shown(k, values[k])));
    return fmt::format("{}", fmt::join(items, ", "));
  }
};

// Each --poses NAME=START:STEP:STOP as fem::parse_pose_sweep reads it, a variable once.
ScheduleGrid parse_grid(const fem::Structure& structure, const std::vector<std::string>& poses) {
  ScheduleGrid grid;
  for (const std::string& text : poses) {
    const std::vector<fem::Pose> sweep = fem::parse_pose_sweep(structure, text);
    const std::string variable = sweep.front().values.begin()->first;  // its only variable
    require(
        std::find(grid.variables.begin(), grid.variables.end(), variable) == grid.variables.end(),
        "--poses {}: {} is scheduled twice", text, variable);
    std::vector<double>& values = grid.values.emplace_back();
    for (const fem::Pose& pose : sweep) values.push_back(pose.values.begin()->second);
    grid.variables.push_back(variable);
  }
  return grid;
}

ScheduleProblem read_problem(const ScheduleOptions& options) {
  require(is_structure(options.plant), "{}: quell schedule needs a structure (.yaml)",
          options.plant.source);
  study::ModelSpec drawn = options.plant;
  drawn.pose.clear();
  fem::Structure structure = model_structure(drawn);
  fem::Pose base =
      options.plant.pose.empty() ? fem::Pose{} : fem::parse_pose(structure, options.plant.pose);
  ScheduleGrid grid = parse_grid(structure, options.poses);
  require(options.move_time == 0.0 || grid.variables.size() == 1,
          "--move-time: the moving arm runs over one scheduling variable, got {} ({})",
          grid.variables.size(), grid_name(grid));
  return {.structure = std::move(structure),
          .base = std::move(base),
          .grid = std::move(grid),
          .specs = plant_specs(options.plant),
          .damping = modal_damping(options.plant)};
}

// One weight per output, or one for all.
Matrix output_weight(const std::vector<double>& q, std::size_t outputs) {
  require(q.size() == 1 || q.size() == outputs,
          "--q-output: expected 1 weight or one per output ({}), got {}", outputs, q.size());
  Vector d(static_cast<Eigen::Index>(outputs));
  for (std::size_t k = 0; k < outputs; ++k) d(Eigen::Index(k)) = q.size() == 1 ? q[0] : q[k];
  return d.asDiagonal();
}

ScheduledController design(const ScheduleProblem& problem, const ScheduleOptions& options) {
  std::vector<StateSpace> plants;
  for (AlignedModalPlant& p : aligned_modal_plants(
           problem.structure, problem.grid, problem.base, problem.specs.inputs,
           problem.specs.outputs, problem.damping, {.modes = options.design_modes}))
    plants.push_back(std::move(p.sys));
  const Eigen::Index m = plants.front().nu(), p = plants.front().ny();
  return schedule_lqg(problem.grid, plants,
                      {.Qy = output_weight(options.q_output, std::size_t(p)),
                       .R = options.r * Matrix::Identity(m, m),
                       .Qn = options.qn * Matrix::Identity(m, m),
                       .Rn = options.rn * Matrix::Identity(p, p)});
}

// The plant at a frozen pose as `quell ss --pose` builds it (--modes, 20 by default).
ModalPlant frozen_plant(const ScheduleProblem& problem, const ScheduleOptions& options,
                        const std::vector<double>& values) {
  const fem::FeModel fe =
      fem::assemble(fem::structure_at_pose(problem.structure, problem.at(values)));
  return modal_state_space(structure_modes(fe, options.plant, problem.specs), problem.specs.inputs,
                           problem.specs.outputs, problem.damping);
}

struct MovingRuns {
  MovingLoop scheduled, fixed;
  MovingLoop dense;  // the designs at every pose of the frozen check (the frozen-pose designs)
};

// The arm moving from the grid's first pose to its last in --move-time s, then --settle s at
// rest, ISO 8608 terrain's acceleration at --terrain-input; the plant of the frozen check's
// `modes` tabulated on its poses; the scheduled controller against the design at the first pose
// and against the designs at every pose of the frozen check, interpolated (the frozen-pose
// designs, as close as that grid).
MovingRuns moving_runs(const ScheduleProblem& problem, const ScheduleOptions& options,
                       const ScheduledController& schedule, const FrozenStability& frozen,
                       Eigen::Index modes) {
  std::vector<InputSpec> inputs = problem.specs.inputs;
  inputs.push_back(parse_input_spec(options.terrain_input));
  std::vector<fem::Pose> poses;
  for (const FrozenLoop& loop : frozen.loops) poses.push_back(problem.at(loop.values));
  const std::string& variable = problem.grid.variables.front();
  std::vector<double> grid;
  std::vector<StateSpace> plants;
  for (AlignedModalPlant& p :
       aligned_modal_plants(problem.structure, poses, inputs, problem.specs.outputs,
                            problem.damping, {.modes = modes})) {
    grid.push_back(p.pose.values.at(variable));
    plants.push_back(std::move(p.sys));
  }
  // the profile over long enough a record for the band's lowest frequency v·n_min (twice what
  // iso8608_profile needs), its first samples the run's
  const Iso8608Options road{.road_class = parse_road_class(options.road_class),
                            .speed = options.speed,
                            .derivatives = true};
  const double run = options.move_time + options.settle;
  const TimeSeries terrain =
      iso8608_profile(road,
                      {.fs = 1.0 / options.dt,
                       .duration = std::max(run, 1.0 / (road.speed * road.n_min)),
                       .name = "zb"},
                      options.seed);
  const Eigen::Index samples = Eigen::Index(std::llround(run / options.dt)) + 1;
  const Matrix acceleration = terrain.values().col(terrain.channel("zb_acc")).head(samples);
  const JointMove move{.from = grid.front(), .to = grid.back(), .duration = options.move_time};
  const Eigen::Index controls = Eigen::Index(problem.specs.inputs.size());
  const StateSpace at_start = scheduled_controller_at(schedule, grid.front());
  ScheduleProblem every_pose = problem;
  every_pose.grid.values.front() = grid;
  const ScheduledController dense = design(every_pose, options);
  const auto simulate = [&](const std::function<StateSpace(double)>& controller) {
    return simulate_moving_loop(grid, plants, controls, controller, move, acceleration, options.dt);
  };
  return {
      .scheduled = simulate([&](double value) { return scheduled_controller_at(schedule, value); }),
      .fixed = simulate([&](double) { return at_start; }),
      .dense = simulate([&](double value) { return scheduled_controller_at(dense, value); })};
}

nlohmann::json moving_json(const MovingLoop& run) {
  return {{"rms", json_vector(run.rms)},
          {"peak_controls", json_vector(run.peak_u)},
          {"diverged", run.diverged}};
}

struct ScheduleResult {
  ScheduledController schedule;
  FrozenStability frozen;
  Eigen::Index check_modes = 0;  // of the frozen loops' plant
  std::optional<MovingRuns> moving;
  std::vector<FrozenMargin> margins;  // --margins: at the grid points
};

nlohmann::json margins_json(const std::vector<FrozenMargin>& margins) {
  nlohmann::json all = nlohmann::json::array();
  for (const FrozenMargin& m : margins) {
    nlohmann::json j = disk_json(m.input);
    j["values"] = m.values;
    all.push_back(std::move(j));
  }
  return all;
}

void print_result(const ScheduleProblem& problem, const ScheduleResult& r, bool json) {
  const ScheduledController& schedule = r.schedule;
  const FrozenStability& frozen = r.frozen;
  const std::optional<MovingRuns>& moving = r.moving;
  if (json) {
    // one variable: also its name, its grid and each loop's value as plain numbers
    const bool one = schedule.grid.variables.size() == 1;
    const auto loop_json = [&](const FrozenLoop& loop) {
      nlohmann::json j{{"values", loop.values},
                       {"grid_point", loop.grid_point},
                       {"stable", loop.stable},
                       {"worst_pole_margin", loop.worst_pole_margin}};
      if (one) j["value"] = loop.values.front();
      return j;
    };
    nlohmann::json loops = nlohmann::json::array();
    for (const FrozenLoop& loop : frozen.loops) loops.push_back(loop_json(loop));
    nlohmann::json worst = loop_json(frozen.worst);
    nlohmann::json result{{"variables", schedule.grid.variables},
                          {"grids", schedule.grid.values},
                          {"controller_states", schedule.plants.front().nx()},
                          {"check_modes", r.check_modes},
                          {"stable", frozen.stable},
                          {"worst", worst},
                          {"loops", loops}};
    if (one) {
      result["variable"] = schedule.grid.variables.front();
      result["grid"] = schedule.grid.values.front();
    }
    if (moving)
      result["moving"] = {{"scheduled", moving_json(moving->scheduled)},
                          {"fixed", moving_json(moving->fixed)},
                          {"frozen_designs", moving_json(moving->dense)}};
    if (!r.margins.empty()) result["margins"] = margins_json(r.margins);
    return print_json(result);
  }
  std::vector<std::string> axes;
  for (std::size_t k = 0; k < schedule.grid.variables.size(); ++k) {
    std::vector<std::string> values;
    for (const double value : schedule.grid.values[k]) values.push_back(problem.shown(k, value));
    axes.push_back(fmt::format("{} = {}", schedule.grid.variables[k], fmt::join(values, ", ")));
  }
  fmt::print("schedule {}: {} LQG designs of {} states at {}\n", grid_name(schedule.grid),
             grid_points(schedule.grid), schedule.plants.front().nx(), fmt::join(axes, "; "));
  fmt::print("frozen loops on the {}-mode plant: {} poses, {}; worst max Re = {:.6g} at {}\n",
             r.check_modes, frozen.loops.size(), frozen.stable ? "all stable" : "NOT all stable",
             frozen.worst.worst_pole_margin, problem.shown(frozen.worst.values));
  if (moving)
    for (const auto& [name, run] : {std::pair{"scheduled", &moving->scheduled},
                                    std::pair{"fixed at the start", &moving->fixed},
                                    std::pair{"frozen-pose designs", &moving->dense}})
      fmt::print("moving, {}: output RMS {:.6g}, peak controls {:.6g}{}\n", name,
                 fmt::join(run->rms, ", "), fmt::join(run->peak_u, ", "),
                 run->diverged ? " (diverged)" : "");
  for (const FrozenMargin& m : r.margins)
    fmt::print(
        "disk margin at {} (multi-loop, plant input): {:.6g}, gain [{:.6g}, {:.6g}], "
        "phase +-{:.6g} deg at {:.6g} rad/s\n",
        problem.shown(m.values), m.input.alpha, m.input.gain_margin[0], m.input.gain_margin[1],
        m.input.phase_margin_deg, m.input.frequency);
}

// "schedule q2: 3 of 19 frozen loops unstable: q2 = 0 deg (max Re λ = 12.3), …" (the first
// five, then how many more).
std::string unstable_loops(const ScheduleProblem& problem, const FrozenStability& frozen) {
  constexpr std::size_t kListed = 5;
  std::vector<std::string> unstable;
  std::size_t count = 0;
  for (const FrozenLoop& loop : frozen.loops)
    if (!loop.stable && ++count <= kListed)
      unstable.push_back(fmt::format("{} (max Re λ = {:.6g})", problem.shown(loop.values),
                                     loop.worst_pole_margin));
  return fmt::format("schedule {}: {} of {} frozen loops unstable: {}{}", grid_name(problem.grid),
                     count, frozen.loops.size(), fmt::join(unstable, ", "),
                     count > kListed ? fmt::format(" and {} more", count - kListed) : "");
}

void run_schedule(const ScheduleOptions& options) {
  const ScheduleProblem problem = read_problem(options);
  ScheduleResult r{.schedule = design(problem, options)};
  const auto plant_at = [&](const std::vector<double>& values) {
    ModalPlant plant = frozen_plant(problem, options, values);
    r.check_modes = (plant.sys.nx() - plant.base_states) / 2;
    return std::move(plant.sys);
  };
  r.frozen = frozen_pose_stability(r.schedule, plant_at, options.between);
  if (options.move_time > 0.0)
    r.moving = moving_runs(problem, options, r.schedule, r.frozen, r.check_modes);
  if (options.margins) r.margins = frozen_disk_margins(r.schedule, plant_at);
  if (!options.output.empty()) write_schedule(r.schedule, options.output);
  print_result(problem, r, options.json);
  if (!r.frozen.stable) throw CheckFailed(unstable_loops(problem, r.frozen));
}

}  // namespace

void add_schedule_command(CLI::App& app) {
  auto options = std::make_shared<ScheduleOptions>();
  CLI::App* command = app.add_subcommand(
      "schedule", "gain-scheduled LQG over pose variables, its frozen-pose stability");
  add_plant_source_options(*command, options->plant);
  command
      ->add_option("--poses", options->poses,
                   "a variable's grid NAME=START:STEP:STOP, e.g. q2=0:30:90deg; repeated for a "
                   "rectangular grid over several (the first the slowest)")
      ->required()
      ->take_all();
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
  command
      ->add_option("--move-time", options->move_time,
                   "s: also run the arm moving across the grid in this time (0: no run)")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--terrain-input", options->terrain_input, "the base input the terrain drives")
      ->capture_default_str();
  command->add_option("--road-class", options->road_class, "ISO 8608 class A-H")
      ->capture_default_str();
  command->add_option("--speed", options->speed, "m/s over the terrain")->capture_default_str();
  command->add_option("--dt", options->dt, "s: the step of the moving run")->capture_default_str();
  command->add_option("--settle", options->settle, "s at rest after the move")
      ->capture_default_str();
  command->add_option("--seed", options->seed, "seed of the terrain")->capture_default_str();
  command->add_flag("--margins", options->margins,
                    "also the multi-loop disk margins of the frozen loops at the grid points");
  command->add_flag("--json", options->json, "print the result as one JSON object");
  command->add_option("-o,--output", options->output,
                      "write the scheduled controller (grid, point plants and gains) to FILE.json");
  command->callback([options] { run_schedule(*options); });
}

}  // namespace quell::cli
