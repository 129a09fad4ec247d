// The robust analysis stage of a study (docs/case-file.md `uncertainty:`): the uncertain
// parameters as the exact LFT of the modal second-order model (Zhou, Doyle & Glover 1996, §10.2;
// quell::uncertain_second_order), the study's controller closed around it; robstab (Packard &
// Doyle 1993, §10), wcgain of the disturbance → performance channel and the Monte-Carlo check
// (MATLAB usample) with the performance output's RMS under the case's disturbance (lsim).
#include "quell/study/robust_stage.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/second_order_model.hpp"
#include "quell/signal/rms.hpp"
#include "quell/simulation/time_response.hpp"
#include "quell/study/control_plant.hpp"

namespace quell::study {
namespace {

using Index = Eigen::Index;

Index position(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  require(it != names.end(), "uncertainty: no signal '{}' in the model", name);
  return Index(it - names.begin());
}

UncertainParameter parameter(const UncertainParameterSpec& p, double nominal) {
  return p.percent ? uncertain_percent(p.name, p.nominal.value_or(nominal), *p.percent)
                   : uncertain_range(p.name, p.nominal.value_or(nominal), *p.lower, *p.upper);
}

// A mode's index (0-based) in the model, checked against its size.
Index mode_index(const UncertainParameterSpec& p, const SecondOrderSystem& s, const char* kind) {
  require(p.mode <= s.n(), "uncertainty: {}: {} of mode {}, but the model has {} modes", p.name,
          kind, p.mode, s.n());
  return p.mode - 1;
}

// A mass at a displacement output: E = cᵀc, c the output's row (the modal row at its DOF); a
// mode's stiffness: E = e_k e_kᵀ on K = diag(ω²); a mode's damping ratio ζ: E = 2ω e_k e_kᵀ on
// C = diag(2ζω); an input's actuator gain (nominal 1: the model's).
AffineParameter affine(const UncertainParameterSpec& p, const SecondOrderSystem& s) {
  using Kind = UncertainParameterSpec::Kind;
  if (p.kind == Kind::mass) {
    const Index i = position(s.output_names, p.output);
    require(s.Cv.row(i).isZero(0.0) && s.Ca.row(i).isZero(0.0),
            "uncertainty: {}: the mass's output '{}' is not a displacement", p.name, p.output);
    const Matrix c = s.Cd.row(i);
    return {
        .parameter = parameter(p, 0.0), .target = AffineTarget::mass, .pattern = c.transpose() * c};
  }
  if (p.kind == Kind::gain) {
    const UncertainParameter g = parameter(p, 1.0);
    require(g.nominal != 0.0, "uncertainty: {}: an actuator gain of nominal 0", p.name);
    return actuator_gain(g, position(s.input_names, p.input));
  }
  const Index k = mode_index(p, s, p.kind == Kind::stiffness ? "stiffness" : "damping");
  const Vector e = Vector::Unit(s.n(), k);
  if (p.kind == Kind::stiffness)
    return {.parameter = parameter(p, s.K.coeff(k, k)),
            .target = AffineTarget::stiffness,
            .pattern = e * e.transpose()};
  const double omega = std::sqrt(s.K.coeff(k, k));
  require(omega > 0.0, "uncertainty: {}: damping of mode {}, a rigid mode (ω = 0)", p.name, p.mode);
  const UncertainParameter zeta = parameter(p, s.C.coeff(k, k) / (2.0 * omega));
  require(zeta.lower >= 0.0, "uncertainty: {}: damping ratio of mode {} from {} < 0", p.name,
          p.mode, zeta.lower);
  return {.parameter = zeta,
          .target = AffineTarget::damping,
          .pattern = 2.0 * omega * e * e.transpose()};
}

// Rows k of the selection: signal `picked[k]` of `count`.
Matrix selection(const std::vector<Index>& picked, Index count) {
  Matrix S = Matrix::Zero(Index(picked.size()), count);
  for (std::size_t k = 0; k < picked.size(); ++k) S(Index(k), picked[k]) = 1.0;
  return S;
}

// The second-order model's outputs: the case's, then for a relative performance output its
// reference (performance_output_specs' OUTPUT_base), and the row over them of each output of
// the control plant: a model output, or the relative one (OUTPUT_rel = OUTPUT − OUTPUT_base).
struct ModelOutputs {
  std::vector<OutputSpec> specs;
  std::string relative;  // the control plant's name of the relative output; "" for none
};

ModelOutputs model_outputs(const StudyModel& model, const ControllerSpec& k) {
  ModelOutputs o{.specs = model.specs.outputs};
  if (k.relative_to.empty()) return o;
  const std::vector<OutputSpec> pair =
      performance_output_specs(model.specs, k.output, k.relative_to);
  o.specs.push_back(pair.back());
  o.relative = pair.front().name + "_rel";
  return o;
}

Vector output_row(const SecondOrderSystem& s, const ModelOutputs& o, const std::string& name) {
  if (name != o.relative) return Vector::Unit(s.ny(), position(s.output_names, name));
  const std::string output = name.substr(0, name.size() - 4);  // OUTPUT_rel
  return Vector::Unit(s.ny(), position(s.output_names, output)) -
         Vector::Unit(s.ny(), position(s.output_names, output + "_base"));
}

// The LFT with only the loop's signals: inputs [w; d; u], outputs [z; e; y], e and y as rows over
// the model's outputs (output_row).
UncertainModel loop_plant(const UncertainModel& all, const SecondOrderSystem& s,
                          const ModelOutputs& o, const StudyController& k) {
  const Index R = all.perturbation_size();
  std::vector<Index> in;
  for (Index i = 0; i < R; ++i) in.push_back(i);
  in.push_back(R + position(s.input_names,
                            k.plant.input_names()[std::size_t(k.signals.disturbances.front())]));
  for (const Index c : k.signals.controls)
    in.push_back(R + position(s.input_names, k.plant.input_names()[std::size_t(c)]));
  std::vector<Index> loop_outputs{k.signals.performance.front()};
  loop_outputs.insert(loop_outputs.end(), k.signals.measured.begin(), k.signals.measured.end());
  Matrix out = Matrix::Zero(R + Index(loop_outputs.size()), all.P.ny());
  out.topLeftCorner(R, R).setIdentity();
  for (std::size_t j = 0; j < loop_outputs.size(); ++j)
    out.row(R + Index(j)).tail(s.ny()) =
        output_row(s, o, k.plant.output_names()[std::size_t(loop_outputs[j])]).transpose();
  return {.P = series(series(StateSpace::gain(selection(in, all.P.nu()).transpose()), all.P),
                      StateSpace::gain(out)),
          .parameters = all.parameters,
          .repetitions = all.repetitions};
}

// The case's delays at the loop plant's controls (its last inputs, in the controller's order).
UncertainModel with_delays(UncertainModel plant, const std::vector<DelaySpec>& delays,
                           const StudyController& k) {
  const Index nu = plant.P.nu() - plant.perturbation_size();
  const Index first = nu - Index(k.signals.controls.size());
  std::vector<std::string> controls;
  for (const Index c : k.signals.controls)
    controls.push_back(k.plant.input_names()[std::size_t(c)]);
  for (const DelaySpec& d : delays) {
    LoopDelay delay{.name = d.name, .max_delay = d.max_delay};
    for (Index j = 0; j < Index(controls.size()); ++j)
      if (d.inputs.empty() ||
          std::find(d.inputs.begin(), d.inputs.end(), controls[std::size_t(j)]) != d.inputs.end())
        delay.inputs.push_back(first + j);
    plant = add_loop_delay(plant, std::move(delay));
  }
  return plant;
}

// The LFT's states [q; q̇] without the modes k whose q_k, q̇_k feed no other state and no output
// (exactly: the rest of the model does not see them). The relative output's rigid translation is
// one: K and C have zero columns for it (ω = 0), so no other state depends on it, a payload's z is
// a row of q̈ (which does not depend on q_k, q̇_k either), and its relative row is zero.
UncertainModel without_unseen_lft_modes(UncertainModel plant) {
  const StateSpace& P = plant.P;
  const Index n = P.nx() / 2;
  std::vector<Index> keep;
  for (Index k = 0; k < n; ++k) {
    const std::vector<Index> pair{k, n + k};
    Matrix feeds = P.A()(Eigen::all, pair);
    feeds.row(k).setZero();  // q_k' = q̇_k: within the pair
    if (!(feeds.isZero(0.0) && P.C()(Eigen::all, pair).isZero(0.0))) keep.push_back(k);
  }
  if (Index(keep.size()) == n) return plant;
  for (Index k = 0, m = Index(keep.size()); k < m; ++k) keep.push_back(n + keep[std::size_t(k)]);
  plant.P = StateSpace(P.A()(keep, keep), P.B()(keep, Eigen::all), P.C()(Eigen::all, keep), P.D());
  return plant;
}

// The loop at the nominal values (u = K y), with its delays at 0.
StateSpace nominal_loop(const UncertainModel& plant, const StateSpace& K) {
  const StateSpace G = instantiate(plant, nominal_values(plant));  // [d; u] → [e; y]
  std::vector<Index> y(std::size_t(K.nu())), u(std::size_t(K.ny()));
  for (Index i = 0; i < K.nu(); ++i) y[std::size_t(i)] = G.ny() - K.nu() + i;
  for (Index i = 0; i < K.ny(); ++i) u[std::size_t(i)] = G.nu() - K.ny() + i;
  return lft(subsystem(G, y, u), K);
}

}  // namespace

double performance_rms(const UncertainModel& plant, const StateSpace& K,
                       const std::vector<double>& values, const TimeSeries& d) {
  const StateSpace loop = lft(instantiate(plant, values), K);  // d → e, u = K y
  if (stability(loop) != Stability::stable) return std::numeric_limits<double>::quiet_NaN();
  return rms(lsim(loop, d.values(), d.t()).y.col(0));
}

StudyRobust robust_stage(const UncertaintySpec& spec, const ModelSpec& model_spec,
                         const StudyModel& model, const ControllerSpec& controller_spec,
                         const StudyController& controller) {
  const ModelOutputs outputs = model_outputs(model, controller_spec);
  const SecondOrderSystem s =
      second_order_model(model.modes, model.specs.inputs, outputs.specs, modal_damping(model_spec));
  std::vector<AffineParameter> parameters;
  for (const UncertainParameterSpec& p : spec.parameters) parameters.push_back(affine(p, s));
  StudyRobust r{.plant =
                    with_delays(without_unseen_lft_modes(loop_plant(
                                    uncertain_second_order(s, parameters), s, outputs, controller)),
                                spec.delays, controller)};
  const StateSpace& K = controller.K;  // u = K y; robstab, wcgain and monte_carlo take u = −K y
  const StateSpace negative(K.A(), K.B(), -K.C(), -K.D());
  const StateSpace loop = nominal_loop(r.plant, K);
  r.nominal_stable = stability(loop) == Stability::stable;
  r.nominal_pole = rightmost_pole(loop);
  // One seed for the lower bound's restarts and the samples, as `quell robstab --seed`.
  if (r.nominal_stable) {
    // The lower bound at every frequency for the report's μ figure; the margin certified over
    // every frequency beside the grid's (spec.certify): a real parameter's μ is a spike that a
    // grid can step over (quell's 5-DOF arm under a 0–0.5 kg payload: grid 0.717, certified
    // 0.01265).
    const bool certify = spec.certify.value_or(nominals_centred(r.plant));
    if (!certify)
      r.warnings.push_back(
          spec.certify ? "no margin certified over every frequency (uncertainty.certify: false): "
                         "the margin holds on robstab's frequency grid, between whose points a "
                         "real parameter's mu can peak"
                       : "no margin certified over every frequency: the ranges grow about "
                         "nominals off their centres (uncertainty.certify: true certifies them by "
                         "a level search of certified sweeps, seconds to minutes); the margin "
                         "holds on robstab's frequency grid");
    r.stability = robstab(
        r.plant, negative,
        {.mussv = {.mussv = {.seed = spec.seed}, .lower_everywhere = true}, .certify = certify});
    try {
      r.worst_case = wcgain(r.plant, negative, {.mussv = {.seed = spec.seed}});
    } catch (const Error& e) {
      r.warnings.push_back(fmt::format("no worst-case gain: {}", e.what()));
    }
  }
  r.monte_carlo = monte_carlo(r.plant, negative, {.samples = spec.samples, .seed = spec.seed});
  r.performance_rms = Vector::Constant(Index(r.monte_carlo.values.size()),
                                       std::numeric_limits<double>::quiet_NaN());
  std::vector<double> stable;
  for (std::size_t k = 0; k < r.monte_carlo.values.size(); ++k) {
    if (!r.monte_carlo.stable[k]) continue;
    r.performance_rms(Index(k)) =
        performance_rms(r.plant, K, r.monte_carlo.values[k], controller.disturbance);
    if (std::isfinite(r.performance_rms(Index(k)))) stable.push_back(r.performance_rms(Index(k)));
  }
  r.performance_rms_histogram = histogram(stable);
  r.performance_rms_distribution = gain_distribution(std::move(stable));
  return r;
}

RobustAtPose robust_at_pose(const UncertaintySpec& spec, const UncertainPose& pose,
                            const ModelSpec& model_spec, const ControllerSpec& controller_spec,
                            const StudyController& controller) {
  ModelSpec at = model_spec;
  at.pose = pose.pose;
  return {.pose = pose.label,
          .robust = robust_stage(spec, at, model_stage(at), controller_spec, controller)};
}

std::size_t worst_pose(const std::vector<RobustAtPose>& poses) {
  require(!poses.empty(), "worst_pose: no poses");
  const auto margin = [](const RobustAtPose& p) {
    return p.robust.stability ? p.robust.stability->margin.lower : -1.0;  // unstable: first
  };
  return std::size_t(std::min_element(poses.begin(), poses.end(),
                                      [&](const RobustAtPose& a, const RobustAtPose& b) {
                                        return margin(a) < margin(b);
                                      }) -
                     poses.begin());
}

}  // namespace quell::study
