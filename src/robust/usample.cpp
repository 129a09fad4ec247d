// Instances of an uncertain model: Fu(P, Δ) at given or seeded random parameter values (MATLAB
// usubs / usample; Zhou, Doyle & Glover 1996, §10.2), each loop delay realized by its Padé
// approximant on its input (Golub & Van Loan, "Matrix Computations", 4th ed., §9.3; MATLAB pade).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/lti/delay.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell/robust/upper_lft.hpp"

namespace quell {
namespace {

std::size_t value_count(const UncertainModel& model) {
  return model.parameters.size() + std::size_t(model.delay_channels());
}

void check_count(const UncertainModel& model, const std::vector<double>& values, const char* what) {
  require(
      values.size() == value_count(model), "{}: {} values for {} uncertain parameters{}", what,
      values.size(), model.parameters.size(),
      model.delays.empty() ? "" : fmt::format(" and {} delay channels", model.delay_channels()));
}

// e^{−sθ} on input `input` of G (Padé), the other inputs unchanged.
StateSpace delayed_input(const StateSpace& G, Eigen::Index input, double theta) {
  StateSpace filter = pade(theta, kDelayPadeOrder);
  if (input > 0) filter = append(StateSpace::gain(Matrix::Identity(input, input)), filter);
  const Eigen::Index after = G.nu() - input - 1;
  if (after > 0) filter = append(filter, StateSpace::gain(Matrix::Identity(after, after)));
  return series(filter, G).with_signals_of(G);
}

}  // namespace

std::vector<std::string> value_names(const UncertainModel& model) {
  std::vector<std::string> names;
  for (const UncertainParameter& p : model.parameters) names.push_back(p.name);
  // A delayed input is named by the plant's name for it, when P has its own (not u1…).
  const std::vector<std::string>& inputs = model.P.input_names();
  const bool named = inputs != numbered_names("u", model.P.nu());
  const Eigen::Index R = model.perturbation_size();
  for (const LoopDelay& d : model.delays)
    for (const Eigen::Index i : d.inputs) {
      const std::string input = named ? inputs[std::size_t(R + i)] : fmt::format("{}", i);
      names.push_back(d.inputs.size() == 1 ? d.name : fmt::format("{}[{}]", d.name, input));
    }
  return names;
}

Matrix perturbation(const UncertainModel& model, const std::vector<double>& values) {
  check_count(model, values, "perturbation");
  const Eigen::Index R = model.perturbation_size();
  Matrix Delta = Matrix::Zero(R, R);
  Eigen::Index at = 0;
  for (std::size_t i = 0; i < model.parameters.size(); ++i) {
    Delta.diagonal()
        .segment(at, model.repetitions[i])
        .setConstant(model.parameters[i].normalized(values[i]));
    at += model.repetitions[i];
  }
  return Delta;
}

std::vector<double> nominal_values(const UncertainModel& model) {
  std::vector<double> values;
  for (const UncertainParameter& p : model.parameters) values.push_back(p.nominal);
  values.resize(values.size() + std::size_t(model.delay_channels()), 0.0);
  return values;
}

bool nominals_centred(const UncertainModel& model) {
  constexpr double kCentred = 1e-12;
  return std::all_of(
      model.parameters.begin(), model.parameters.end(),
      [](const UncertainParameter& p) { return std::abs(p.normalized(p.nominal)) <= kCentred; });
}

StateSpace evaluate(const UncertainModel& model, const std::vector<double>& values) {
  StateSpace G = upper_lft(model.P, perturbation(model, values));  // checks the count
  std::size_t k = model.parameters.size();
  for (const LoopDelay& d : model.delays)
    for (const Eigen::Index input : d.inputs) {
      const double theta = values[k++];
      require(std::isfinite(theta) && theta >= 0.0,
              "evaluate: delay '{}' is {} s (expected finite and ≥ 0)", d.name, theta);
      if (theta > 0.0) G = delayed_input(G, input, theta);
    }
  return G;
}

StateSpace instantiate(const UncertainModel& model, const std::vector<double>& values) {
  check_count(model, values, "instantiate");
  for (std::size_t i = 0; i < model.parameters.size(); ++i) {
    const UncertainParameter& p = model.parameters[i];
    require(p.lower <= values[i] && values[i] <= p.upper,
            "instantiate: '{}' = {} is outside its range [{}, {}]", p.name, values[i], p.lower,
            p.upper);
  }
  std::size_t k = model.parameters.size();
  for (const LoopDelay& d : model.delays)
    for (std::size_t j = 0; j < d.inputs.size(); ++j, ++k)
      require(0.0 <= values[k] && values[k] <= d.max_delay,
              "instantiate: delay '{}' = {} s is outside [0, {}]", d.name, values[k], d.max_delay);
  return evaluate(model, values);
}

std::vector<std::vector<double>> usample(const UncertainModel& model, int count,
                                         std::uint64_t seed) {
  require(count >= 0, "usample: count is {} (expected ≥ 0)", count);
  std::mt19937_64 generator(seed);
  std::vector<std::vector<double>> samples;
  for (int k = 0; k < count; ++k) {
    std::vector<double> values;
    for (const UncertainParameter& p : model.parameters)
      values.push_back(std::uniform_real_distribution<double>(p.lower, p.upper)(generator));
    for (const LoopDelay& d : model.delays)
      values.insert(values.end(), d.inputs.size(),
                    std::uniform_real_distribution<double>(0.0, d.max_delay)(generator));
    samples.push_back(std::move(values));
  }
  return samples;
}

}  // namespace quell
