// Reading an uncertain second-order plant for the robust commands: the matrices of a file and
// the parameters of `--param` options, made into the exact LFT of quell::uncertain_second_order
// (Zhou, Doyle & Glover 1996, §10.2).
#include "uncertain_plant_input.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "quell/base/error.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/robust/affine_parameter_text.hpp"

namespace quell::cli {

SecondOrderSystem read_second_order_system(const std::string& path) {
  const MatrixSet set = read_matrices(path);
  const auto get = [&](const char* name) { return require_matrix(set, name, path).value; };
  SecondOrderSystem s;
  const Matrix M = get("M"), K = get("K");
  s.M = M.sparseView();
  s.K = K.sparseView();
  s.F = get("F");
  s.Cd = get("Cd");
  const auto optional = [&](const char* name, Eigen::Index rows, Eigen::Index cols) {
    const auto it = set.find(name);
    return it == set.end() ? Matrix(Matrix::Zero(rows, cols)) : it->second.value;
  };
  const Eigen::Index n = M.rows(), m = s.F.cols(), p = s.Cd.rows();
  s.C = optional("C", n, n).sparseView();
  s.Cv = optional("Cv", p, n);
  s.Ca = optional("Ca", p, n);
  s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(p, m);
  for (Eigen::Index j = 0; j < m; ++j) s.input_names.push_back(fmt::format("u{}", j + 1));
  for (Eigen::Index i = 0; i < p; ++i) s.output_names.push_back(fmt::format("y{}", i + 1));
  try {
    check(s);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(fmt::format("{}: {}", path, e.what()));
  }
  return s;
}

UncertainModel read_uncertain_plant(const std::string& path, const std::vector<std::string>& params,
                                    bool delay) {
  const SecondOrderSystem system = read_second_order_system(path);
  require(!params.empty() || delay,
          "{}: no uncertain parameters (expected at least one --param spring,... or mass,..., or "
          "--delay TAU)",
          path);
  std::vector<AffineParameter> parameters;
  for (const std::string& text : params)
    parameters.push_back(parse_affine_parameter(text, system.n()));
  return uncertain_second_order(system, parameters);
}

UncertainModel with_control_delay(const UncertainModel& plant, double max_delay,
                                  Eigen::Index controls) {
  require(std::isfinite(max_delay) && max_delay > 0.0,
          "--delay is {} s (expected a finite delay > 0)", max_delay);
  const Eigen::Index nu = plant.P.nu() - plant.perturbation_size();
  LoopDelay delay{.name = "delay", .max_delay = max_delay};
  for (Eigen::Index i = nu - controls; i < nu; ++i) delay.inputs.push_back(i);
  return add_loop_delay(plant, std::move(delay));
}

}  // namespace quell::cli
