// Instances of an uncertain model: Fu(P, Δ) at given or seeded random parameter values (MATLAB
// usubs / usample; Zhou, Doyle & Glover 1996, §10.2).
#include <random>
#include <utility>

#include "quell/base/error.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell/robust/upper_lft.hpp"

namespace quell {

Matrix perturbation(const UncertainModel& model, const std::vector<double>& values) {
  require(values.size() == model.parameters.size(),
          "perturbation: {} values for {} uncertain parameters", values.size(),
          model.parameters.size());
  const Eigen::Index R = model.perturbation_size();
  Matrix Delta = Matrix::Zero(R, R);
  Eigen::Index at = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    Delta.diagonal()
        .segment(at, model.repetitions[i])
        .setConstant(model.parameters[i].normalized(values[i]));
    at += model.repetitions[i];
  }
  return Delta;
}

StateSpace instantiate(const UncertainModel& model, const std::vector<double>& values) {
  require(values.size() == model.parameters.size(),
          "instantiate: {} values for {} uncertain parameters", values.size(),
          model.parameters.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const UncertainParameter& p = model.parameters[i];
    require(p.lower <= values[i] && values[i] <= p.upper,
            "instantiate: '{}' = {} is outside its range [{}, {}]", p.name, values[i], p.lower,
            p.upper);
  }
  return upper_lft(model.P, perturbation(model, values));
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
    samples.push_back(std::move(values));
  }
  return samples;
}

}  // namespace quell
