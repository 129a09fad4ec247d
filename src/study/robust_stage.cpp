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
#include <optional>

#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/second_order_model.hpp"
#include "quell/signal/rms.hpp"
#include "quell/simulation/time_response.hpp"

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
// C = diag(2ζω).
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

// The disturbance input and the performance output of the loop, in the second-order model's
// signals; none when either is not one of them (a relative output of the control plant).
struct Channel {
  Index input = 0, output = 0;
};

std::optional<Channel> channel(const SecondOrderSystem& s, const StudyController& k) {
  const std::string& d = k.plant.input_names()[std::size_t(k.signals.disturbances.front())];
  const std::string& e = k.plant.output_names()[std::size_t(k.signals.performance.front())];
  const auto input = std::find(s.input_names.begin(), s.input_names.end(), d);
  const auto output = std::find(s.output_names.begin(), s.output_names.end(), e);
  if (input == s.input_names.end() || output == s.output_names.end()) return std::nullopt;
  return Channel{Index(input - s.input_names.begin()), Index(output - s.output_names.begin())};
}

// The LFT with only the loop's signals: inputs [w; d; u], outputs [z; e; y] ([w; u], [z; y]
// without a channel).
UncertainModel loop_plant(const UncertainModel& all, const SecondOrderSystem& s,
                          const StudyController& k, const std::optional<Channel>& d_to_e) {
  const Index R = all.perturbation_size();
  std::vector<Index> in, out;
  for (Index i = 0; i < R; ++i) {
    in.push_back(i);
    out.push_back(i);
  }
  if (d_to_e) {
    in.push_back(R + d_to_e->input);
    out.push_back(R + d_to_e->output);
  }
  for (const Index c : k.signals.controls)
    in.push_back(R + position(s.input_names, k.plant.input_names()[std::size_t(c)]));
  for (const Index m : k.signals.measured)
    out.push_back(R + position(s.output_names, k.plant.output_names()[std::size_t(m)]));
  return {.P = series(series(StateSpace::gain(selection(in, all.P.nu()).transpose()), all.P),
                      StateSpace::gain(selection(out, all.P.ny()))),
          .parameters = all.parameters,
          .repetitions = all.repetitions};
}

bool centre_stable(const UncertainModel& plant, const StateSpace& K) {
  std::vector<double> centres;
  for (const UncertainParameter& p : plant.parameters) centres.push_back(p.center());
  const StateSpace G = instantiate(plant, centres);  // [d; u] → [e; y]
  std::vector<Index> y(std::size_t(K.nu())), u(std::size_t(K.ny()));
  for (Index i = 0; i < K.nu(); ++i) y[std::size_t(i)] = G.ny() - K.nu() + i;
  for (Index i = 0; i < K.ny(); ++i) u[std::size_t(i)] = G.nu() - K.ny() + i;
  return stability(lft(subsystem(G, y, u), K)) == Stability::stable;  // u = K y
}

}  // namespace

double performance_rms(const UncertainModel& plant, const StateSpace& K,
                       const std::vector<double>& values, const TimeSeries& d) {
  const StateSpace loop = lft(instantiate(plant, values), K);  // d → e, u = K y
  if (stability(loop) != Stability::stable) return std::numeric_limits<double>::quiet_NaN();
  return rms(lsim(loop, d.values(), d.t()).y.col(0));
}

StudyRobust robust_stage(const UncertaintySpec& spec, const ModelSpec& model_spec,
                         const StudyModel& model, const StudyController& controller) {
  const SecondOrderSystem s = second_order_model(model.modes, model.specs.inputs,
                                                 model.specs.outputs, modal_damping(model_spec));
  std::vector<AffineParameter> parameters;
  for (const UncertainParameterSpec& p : spec.parameters) parameters.push_back(affine(p, s));
  const std::optional<Channel> d_to_e = channel(s, controller);
  StudyRobust r{.plant = loop_plant(uncertain_second_order(s, parameters), s, controller, d_to_e)};
  const StateSpace& K = controller.K;  // u = K y; robstab, wcgain and monte_carlo take u = −K y
  const StateSpace negative(K.A(), K.B(), -K.C(), -K.D());
  r.centre_stable = centre_stable(r.plant, K);
  if (!d_to_e)
    r.warnings.push_back(fmt::format(
        "no worst-case gain or RMS distribution: the disturbance '{}' or the output '{}' is not a "
        "signal of the modal model (a relative output)",
        controller.input, controller.output));
  // One seed for the lower bound's restarts and the samples, as `quell robstab --seed`.
  if (r.centre_stable) {
    // The lower bound at every frequency for the report's μ figure; the margin certified over
    // every frequency beside the grid's.
    r.stability = robstab(
        r.plant, negative,
        {.mussv = {.mussv = {.seed = spec.seed}, .lower_everywhere = true}, .certify = true});
    if (d_to_e) {
      try {
        r.worst_case = wcgain(r.plant, negative, {.mussv = {.seed = spec.seed}});
      } catch (const Error& e) {
        r.warnings.push_back(fmt::format("no worst-case gain: {}", e.what()));
      }
    }
  }
  r.monte_carlo = monte_carlo(r.plant, negative, {.samples = spec.samples, .seed = spec.seed});
  if (!d_to_e) return r;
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

}  // namespace quell::study
