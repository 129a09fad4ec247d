// The controller stage of `quell run`: LQG (MATLAB lqg) or H∞ mixed sensitivity in augw's
// disturbance form with a sensor-noise input (Skogestad & Postlethwaite, "Multivariable Feedback
// Control", 2nd ed., §3.8 and §9.3; the weights of docs/hinf-designs.md), designed on the reduced
// model and verified on the full one as the thesis's FOL/FCL/ROL/RCL (sections 4.4–4.5,
// Appendix O); the controller reduced (Zhou, Doyle & Glover 1996, §7.2) or sampled (Franklin,
// Powell & Workman, §6.3) on request, each checked on the full plant.
#include "run_control.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/control/augw.hpp"
#include "quell/control/controller_reduction.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/lqg.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/reduction/modred.hpp"
#include "quell/reduction/reduce.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Index = Eigen::Index;

const OutputSpec& output_spec(const PlantSpecs& specs, const std::string& name) {
  for (const OutputSpec& out : specs.outputs)
    if (out.name == name) return out;
  throw InvalidArgument(fmt::format("controller.output: no output '{}'", name));
}

// The modes (state pairs q_k, q̇_k of the modal plant) whose output columns are exactly zero:
// they do not change the input-output map and are removed exactly (a modal A is block diagonal).
StateSpace without_unseen_modes(const StateSpace& sys, Index modes) {
  std::vector<Index> unseen;
  for (Index k = 0; k < modes; ++k)
    if (sys.C().col(2 * k).isZero(0.0) && sys.C().col(2 * k + 1).isZero(0.0))
      unseen.insert(unseen.end(), {2 * k, 2 * k + 1});
  return unseen.empty() ? sys : modred(sys, unseen, ModredMethod::truncate);
}

}  // namespace

StateSpace control_plant(const Case& c, const ModalModel& modes, const PlantSpecs& specs,
                         const StateSpace& full, const std::vector<OutputSpec>& extra) {
  const ControllerCase& k = *c.controller;
  if (k.relative_to.empty() && extra.empty()) {
    std::vector<Index> inputs(std::size_t(full.nu()));
    for (Index i = 0; i < full.nu(); ++i) inputs[std::size_t(i)] = i;
    return subsystem(full, {full.output_index(k.output)}, inputs)
        .with_input_groups(full.input_groups());
  }
  const OutputSpec& out = output_spec(specs, k.output);
  std::vector<OutputSpec> outputs{out};
  const bool relative = !k.relative_to.empty();
  if (relative) {
    OutputSpec base = out;
    base.name = out.name + "_base";
    base.dof = k.relative_to;
    outputs.push_back(base);
  }
  outputs.insert(outputs.end(), extra.begin(), extra.end());
  const StateSpace all =
      modal_state_space(modes, specs.inputs, outputs, modal_damping(c.model)).sys;
  // [output − base; extra] (or [output; extra]).
  const Index n = Index(extra.size());
  Matrix combine = Matrix::Zero(1 + n, all.ny());
  combine(0, 0) = 1.0;
  if (relative) combine(0, 1) = -1.0;
  combine.bottomRightCorner(n, n).setIdentity();
  std::vector<std::string> names{relative ? out.name + "_rel" : out.name};
  for (const OutputSpec& e : extra) names.push_back(e.name);
  return without_unseen_modes(series(all, StateSpace::gain(combine)), modes.modes())
      .with_output_names(names)
      .with_input_groups(all.input_groups());
}

namespace {

// The design model: the control plant reduced as the case's reduction (to design_order when
// given); the full control plant when the case reduces nothing.
StateSpace reduced_design_model(const Case& c, const StateSpace& plant) {
  const ControllerCase& k = *c.controller;
  if (!k.design_order && !c.reduction) return plant;
  ReductionOptions options{.method = c.reduction ? c.reduction->method : ReductionMethod::match_dc};
  if (k.design_order)
    options.order = k.design_order;
  else
    options.order = c.reduction->order, options.tol = c.reduction->tol;
  if (c.reduction && k.relative_to.empty()) options.rigid = c.reduction->rigid;
  options.compute_hinf_error = false;
  return reduce(plant, options).sys;
}

struct Design {
  StateSpace K;  // u = K y
  json results;
};

Design lqg_design(const ControllerCase& k, const StateSpace& reduced, Index control) {
  const StateSpace plant = subsystem(reduced, std::vector<Index>{0}, std::vector<Index>{control});
  const QuadraticWeights w =
      output_weights(plant, Matrix::Constant(1, 1, k.q_output), Matrix::Constant(1, 1, k.r));
  const LqgDesign d = lqg(plant, {.Q = w.Q,
                                  .R = w.R,
                                  .N = w.N,
                                  .Qn = Matrix::Constant(1, 1, k.qn),
                                  .Rn = Matrix::Constant(1, 1, k.rn)});
  return {d.controller, {{"type", "lqg"}}};
}

// G restricted to [controls; scale·d̃] → y, plus the sensor noise n through Wn at y:
// inputs [controls, d̃, n], groups "control" and "disturbance" (augw's disturbance form).
StateSpace hinf_plant(const HinfCase& h, const StateSpace& G, const LoopSignals& s) {
  const Index k = Index(s.controls.size());
  std::vector<Index> inputs = s.controls;
  inputs.push_back(s.disturbances.front());
  Matrix scale = Matrix::Identity(k + 1, k + 1);
  scale(k, k) = h.disturbance_scale;
  StateSpace plant = series(StateSpace::gain(scale), subsystem(G, s.measured, inputs));
  std::vector<Index> controls, disturbances{k};
  for (Index i = 0; i < k; ++i) controls.push_back(i);
  if (h.noise) {
    plant = series(append(plant, weight_model(*h.noise)), StateSpace::gain(Matrix::Ones(1, 2)));
    disturbances.push_back(k + 1);
  }
  return plant.with_input_groups(
      StateSpace::Groups{{"control", controls}, {"disturbance", disturbances}});
}

Design hinf_design(const HinfCase& h, const StateSpace& reduced, const LoopSignals& s) {
  std::vector<StateSpace> effort;
  for (std::size_t i = 0; i < h.controls.size(); ++i)
    effort.push_back(weight_model(h.effort.size() == 1 ? h.effort.front() : h.effort[i]));
  const StateSpace P = augw(hinf_plant(h, reduced, s), weight_model(h.performance),
                            diagonal_weight(effort), std::nullopt);
  const HinfResult r = hinfsyn(P, 1, Index(h.controls.size()));
  return {r.K,
          {{"type", "hinf"},
           {"gamma", json_number(r.gamma)},
           {"closed_loop_hinf_design", json_number(r.closed_loop_hinf)},
           {"shift_used", json_number(r.shift_used)},
           {"warnings", r.warnings}}};
}

json loop_json(const LoopCase& c) {
  json hinf = json::array();
  for (const double v : c.analysis.hinf_db) hinf.push_back(json_number(v));
  return {{"stable", c.analysis.stable},
          {"worst_pole_margin", json_number(c.analysis.worst_pole_margin)},
          {"worst_pole",
           {json_number(c.analysis.worst_pole.real()), json_number(c.analysis.worst_pole.imag())}},
          {"hinf_db", hinf},
          {"hinf_db_total", json_number(c.analysis.hinf_db_total)},
          {"peak", json_vector(c.response.peak)}};
}

// Column j of a loop's response, or NaN where the loop was not simulated (unstable).
Vector response_column(const LoopCase& c, Index j, Index samples) {
  if (c.response.response.y.rows() != samples)
    return Vector::Constant(samples, std::numeric_limits<double>::quiet_NaN());
  return c.response.response.y.col(j);
}

const std::vector<std::pair<const char*, const LoopCase LoopComparison::*>> kLoops{
    {"FOL", &LoopComparison::full_open},
    {"FCL", &LoopComparison::full_closed},
    {"ROL", &LoopComparison::reduced_open},
    {"RCL", &LoopComparison::reduced_closed}};

void loop_figures(const LoopComparison& loops, const Vector& t, const Vector& f,
                  const fs::path& dir, Figures& figures) {
  const std::vector<std::string>& outputs =
      loops.full_closed.analysis.disturbance_loop.output_names();
  std::vector<Curve> tip, effort;
  for (const auto& [name, member] : kLoops)
    tip.push_back({name, response_column(loops.*member, 0, t.size())});
  for (std::size_t j = 1; j < outputs.size(); ++j)
    for (const char* name : {"FCL", "RCL"}) {
      const LoopCase& l = name == std::string("FCL") ? loops.full_closed : loops.reduced_closed;
      effort.push_back(
          {fmt::format("{} {}", name, outputs[j]), response_column(l, Index(j), t.size())});
    }
  line_figure(t, tip, {.x = "t [s]", .y = outputs.front()}, dir / "loops.csv", dir / "loops.svg");
  figures.push_back({"loops.svg",
                     fmt::format("{} under the disturbance: full/reduced, open/closed loop "
                                 "(FOL/FCL/ROL/RCL)",
                                 outputs.front()),
                     "controller"});
  if (!effort.empty()) {
    line_figure(t, effort, {.x = "t [s]", .y = "control effort"}, dir / "efforts.csv",
                dir / "efforts.svg");
    figures.push_back(
        {"efforts.svg", "control efforts of the closed loops (FCL, RCL)", "controller"});
  }
  std::vector<Curve> sv;
  for (const auto& [name, member] : kLoops) {
    const StateSpace& loop = (loops.*member).analysis.disturbance_loop;
    const SigmaResponse s =
        sigma(subsystem(loop, {0}, std::vector<Index>{0}), 2.0 * std::numbers::pi * f);
    sv.push_back({name, 20.0 * s.sv.col(0).array().log10()});
  }
  line_figure(f, sv, {.x = "f [Hz]", .y = "|T_yd| [dB]", .log_x = true}, dir / "loops_sigma.csv",
              dir / "loops_sigma.svg");
  figures.push_back({"loops_sigma.svg",
                     "disturbance-to-output gain (singular value), open vs closed loop",
                     "controller"});
}

json reduced_controller(const ControllerReductionCase& r, const StateSpace& K,
                        const StateSpace& plant, const LoopSignals& s) {
  const ControllerReduction red = reduce_controller(K, {.method = r.method, .order = r.order});
  const LoopAnalysis a = analyze_loop(plant, red.controller, s);
  return {{"states", red.controller.nx()},
          {"error_bound", json_number(red.error_bound)},
          {"stable", a.stable},
          {"worst_pole_margin", json_number(a.worst_pole_margin)},
          {"hinf_db", json_number(a.hinf_db.front())}};
}

json discretized(const DiscretizationCase& d, const StateSpace& K, const StateSpace& plant,
                 const LoopSignals& s) {
  const DiscreteLoop loop = discretize_loop(plant, K, s, d.sample_time, {.method = d.method});
  return {{"states", loop.controller.nx()},
          {"sample_time", json_number(d.sample_time)},
          {"stable", loop.analysis.stable},
          {"worst_pole_margin", json_number(loop.analysis.worst_pole_margin)},
          {"hinf_db", json_number(loop.analysis.hinf_db.front())}};
}

}  // namespace

ControlStage controller_stage(const Case& c, const ModalModel& modes, const PlantSpecs& specs,
                              const StateSpace& full, const TimeSeries& d, const Vector& f_hz,
                              const fs::path& dir, Figures& figures) {
  const ControllerCase& k = *c.controller;
  const StateSpace plant = control_plant(c, modes, specs, full, {});
  const StateSpace reduced = reduced_design_model(c, plant);
  const std::string input = d.names().front();
  const std::vector<std::string> controls = k.type == ControllerCase::Type::lqg
                                                ? std::vector<std::string>{k.control_input}
                                                : k.hinf.controls;
  const LoopSignals signals = loop_signals(plant, {input}, controls, {plant.output_names().front()},
                                           {plant.output_names().front()});
  Design design = k.type == ControllerCase::Type::lqg
                      ? lqg_design(k, reduced, signals.controls.front())
                      : hinf_design(k.hinf, reduced, signals);
  write_model(design.K, dir / "controller.mat");
  const LoopComparison loops = compare_loops(plant, reduced, design.K, signals, d.values(), d.t());
  write_model(loops.full_closed.analysis.disturbance_loop, dir / "closed_loop.mat");
  json& r = design.results;
  r["controller_states"] = design.K.nx();
  r["designed_on_states"] = reduced.nx();
  r["plant_states"] = plant.nx();
  r["loop_outputs"] = loops.full_closed.analysis.disturbance_loop.output_names();
  for (const auto& [name, member] : kLoops) r["loops"][name] = loop_json(loops.*member);
  r["stable_on_full"] = loops.full_closed.analysis.stable;
  // FOL − FCL of the output's H∞ norm ("inf" for an open loop with rigid modes); absent when
  // the closed loop's norm is not finite.
  const double open_db = loops.full_open.analysis.hinf_db.front();
  const double closed_db = loops.full_closed.analysis.hinf_db.front();
  if (std::isfinite(closed_db)) r["reduction_db"] = json_number(open_db - closed_db);
  r["peak_open"] = json_number(loops.full_open.response.peak(0));
  r["peak_closed"] = json_number(loops.full_closed.response.peak(0));
  if (k.reduce) r["reduced_controller"] = reduced_controller(*k.reduce, design.K, plant, signals);
  if (k.discretize) r["discretized"] = discretized(*k.discretize, design.K, plant, signals);
  loop_figures(loops, d.t(), f_hz, dir, figures);
  return {std::move(r), {signals, loops, plant, design.K, input, plant.output_names().front()}};
}

}  // namespace quell::cli
