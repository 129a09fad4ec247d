// The modal state-space model of thesis section 3.3 (eqs. 3-32 to 3-35; Gawronski, Advanced
// Structural Dynamics and Active Control of Structures, 2004, section 2.2.2, "modal form 1"):
// states [q_k, q̇_k] per mode, q̈_k + 2ζ_kω_k q̇_k + ω_k² q_k = b_k u, y from the mode rows.
// Base excitation follows Chopra, Dynamics of Structures, 4th ed., section 13.1: relative
// coordinates, modal load −Γ a_b, absolute outputs add the base motion.
#include "quell/modal/modal_state_space.hpp"

#include <fmt/format.h>

#include "plant_rows.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using Eigen::Index;

std::vector<std::string> state_names(Index modes) {
  std::vector<std::string> names;
  for (Index k = 1; k <= modes; ++k) {
    names.push_back(fmt::format("q{}", k));
    names.push_back(fmt::format("q{}_dot", k));
  }
  return names;
}

StateSpace::Groups role_groups(const std::vector<InputSpec>& inputs) {
  StateSpace::Groups groups{{"control", {}}, {"disturbance", {}}};
  for (std::size_t j = 0; j < inputs.size(); ++j)
    groups[inputs[j].role == InputRole::control ? "control" : "disturbance"].push_back(Index(j));
  return groups;
}

// The base inputs whose motion some absolute displacement or velocity output sees: they get
// the states [x_b, v_b], in input order.
std::vector<Index> base_state_inputs(const Eigen::MatrixXd& seen,
                                     const std::vector<OutputSpec>& outputs) {
  std::vector<Index> result;
  for (Index j = 0; j < seen.cols(); ++j)
    for (std::size_t i = 0; i < outputs.size(); ++i)
      if (seen(Index(i), j) != 0.0 && outputs[i].quantity != OutputQuantity::acceleration) {
        result.push_back(j);
        break;
      }
  return result;
}

}  // namespace

ModalPlant modal_state_space(const ModalModel& modal, const std::vector<InputSpec>& inputs,
                             const std::vector<OutputSpec>& outputs, const ModalDamping& damping) {
  check_plant_specs(inputs, outputs);
  const Index N = modal.modes(), m = Index(inputs.size()), p = Index(outputs.size());
  const Eigen::VectorXd& omega = modal.omega();
  const Eigen::VectorXd two_zeta_omega = damping.two_zeta_omega(omega);
  const Eigen::MatrixXd Bq = detail::modal_input_rows(modal, inputs);
  const Eigen::MatrixXd Cq = detail::modal_output_rows(modal, outputs);
  const Eigen::MatrixXd seen = detail::base_motion_seen(modal, inputs, outputs);
  const std::vector<Index> based = base_state_inputs(seen, outputs);
  const Index n = 2 * N + 2 * Index(based.size());

  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, m);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(p, n), D = Eigen::MatrixXd::Zero(p, m);
  for (Index k = 0; k < N; ++k) {
    A(2 * k, 2 * k + 1) = 1.0;
    A(2 * k + 1, 2 * k) = -omega[k] * omega[k];
    A(2 * k + 1, 2 * k + 1) = -two_zeta_omega[k];
    B.row(2 * k + 1) = Bq.row(k);
  }
  for (Index i = 0; i < p; ++i) {
    for (Index k = 0; k < N; ++k) switch (outputs[std::size_t(i)].quantity) {
        case OutputQuantity::displacement:
          C(i, 2 * k) = Cq(i, k);
          break;
        case OutputQuantity::velocity:
          C(i, 2 * k + 1) = Cq(i, k);
          break;
        case OutputQuantity::acceleration:  // ÿ = Σ c_k q̈_k = Σ c_k (−ω_k² q_k − 2ζ_kω_k q̇_k + b_k
                                            // u)
          C(i, 2 * k) = -Cq(i, k) * omega[k] * omega[k];
          C(i, 2 * k + 1) = -Cq(i, k) * two_zeta_omega[k];
          break;
      }
    if (outputs[std::size_t(i)].quantity == OutputQuantity::acceleration)
      D.row(i) = Cq.row(i) * Bq + seen.row(i);  // + the base acceleration of absolute outputs
  }
  std::vector<std::string> names = state_names(N);
  for (std::size_t b = 0; b < based.size(); ++b) {
    const Index x = 2 * N + 2 * Index(b), j = based[b];
    A(x, x + 1) = 1.0;  // ẋ_b = v_b, v̇_b = a_b
    B(x + 1, j) = 1.0;
    for (Index i = 0; i < p; ++i) {
      const OutputQuantity quantity = outputs[std::size_t(i)].quantity;
      if (quantity == OutputQuantity::displacement) C(i, x) += seen(i, j);
      if (quantity == OutputQuantity::velocity) C(i, x + 1) += seen(i, j);
    }
    names.push_back(inputs[std::size_t(j)].name + "_x");
    names.push_back(inputs[std::size_t(j)].name + "_v");
  }
  StateSpace sys = StateSpace(std::move(A), std::move(B), std::move(C), std::move(D))
                       .with_state_names(std::move(names))
                       .with_input_names(detail::signal_names(inputs))
                       .with_output_names(detail::signal_names(outputs))
                       .with_input_groups(role_groups(inputs));
  return {std::move(sys), modal.rigid_modes(), 2 * Index(based.size())};
}

}  // namespace quell
