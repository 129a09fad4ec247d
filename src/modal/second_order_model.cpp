// Second-order structural models M q̈ + C q̇ + K q = F u over the free DOFs of an FE model or
// over modal coordinates (thesis sections 3.2-3.3; base excitation in relative coordinates with
// the inertial load −M r a_b, Chopra, Dynamics of Structures, 4th ed., section 13.1).
#include "quell/modal/second_order_model.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "plant_rows.hpp"
#include "quell/base/error.hpp"
#include "quell/modal/participation.hpp"

namespace quell {
namespace {

using Eigen::Index;

fem::Component direction_of(const std::string& name) {
  for (const fem::Component c : {fem::Component::ux, fem::Component::uy, fem::Component::uz})
    if (fem::component_name(c) == name) return c;
  throw InvalidArgument(fmt::format("base direction: expected ux, uy or uz, got '{}'", name));
}

// The generalized force of one input over the free DOFs of `fe`.
Eigen::VectorXd fe_input(const fem::FeModel& fe, const InputSpec& in) {
  switch (in.kind) {
    case InputKind::torque_pair: {
      const Eigen::VectorXd pair =
          Eigen::VectorXd(fe.dofs.functional(in.dofs.at(0)) - fe.dofs.functional(in.dofs.at(1)));
      require(pair.any(),
              "expected a torque pair between two different DOFs, got '{}' and '{}' "
              "that are the same DOF (or both fixed)",
              in.dofs[0], in.dofs[1]);
      return pair;
    }
    case InputKind::base_acceleration: {
      const fem::Component d = direction_of(in.dofs.at(0));
      const auto fixed = base_directions(fe);
      require(std::find(fixed.begin(), fixed.end(), d) != fixed.end(),
              "expected a base direction that a support fixes, got {} (the base is free in {}: "
              "apply a force at the base DOF instead)",
              in.dofs[0], in.dofs[0]);
      return -base_inertia_load(fe, d);
    }
    case InputKind::force:
      break;
  }
  return Eigen::VectorXd(fe.dofs.functional(in.dofs.at(0)));
}

// The base translation an absolute output sees per unit motion of each base input (1 × m):
// 1 when its DOF is a translation in the base direction (a fixed DOF included), else 0.
Eigen::RowVectorXd fe_base_seen(const fem::FeModel& fe, const std::vector<InputSpec>& inputs,
                                const OutputSpec& out) {
  Eigen::RowVectorXd seen = Eigen::RowVectorXd::Zero(Index(inputs.size()));
  if (out.frame == OutputFrame::relative) return seen;
  const fem::Component c = fem::parse_dof_address(fe.dofs.structure(), out.dof).component;
  for (std::size_t j = 0; j < inputs.size(); ++j)
    if (inputs[j].kind == InputKind::base_acceleration)
      seen[Index(j)] = direction_of(inputs[j].dofs.at(0)) == c ? 1.0 : 0.0;
  return seen;
}

// Sets the output maps of `system` (sized p × n and p × m, zero) from the rows at the outputs.
void set_outputs(SecondOrderSystem& system, const std::vector<OutputSpec>& outputs,
                 const Eigen::MatrixXd& rows, const Eigen::MatrixXd& seen) {
  const Index n = rows.cols(), m = seen.cols(), p = Index(outputs.size());
  system.Cd = system.Cv = system.Ca = Eigen::MatrixXd::Zero(p, n);
  system.base_displacement = system.base_velocity = system.base_acceleration =
      Eigen::MatrixXd::Zero(p, m);
  for (Index i = 0; i < p; ++i) switch (outputs[std::size_t(i)].quantity) {
      case OutputQuantity::displacement:
        system.Cd.row(i) = rows.row(i);
        system.base_displacement.row(i) = seen.row(i);
        break;
      case OutputQuantity::velocity:
        system.Cv.row(i) = rows.row(i);
        system.base_velocity.row(i) = seen.row(i);
        break;
      case OutputQuantity::acceleration:
        system.Ca.row(i) = rows.row(i);
        system.base_acceleration.row(i) = seen.row(i);
        break;
    }
  system.output_names = detail::signal_names(outputs);
}

Eigen::SparseMatrix<double> diagonal(const Eigen::VectorXd& d) {
  Eigen::SparseMatrix<double> m(d.size(), d.size());
  m.setIdentity();
  m.diagonal() = d;
  return m;
}

}  // namespace

SecondOrderSystem second_order_model(const fem::FeModel& fe, const std::vector<InputSpec>& inputs,
                                     const std::vector<OutputSpec>& outputs,
                                     const RayleighDamping& damping) {
  check_plant_specs(inputs, outputs);
  (void)ModalDamping::rayleigh(damping);  // checks α, β ≥ 0 and finite
  const Index n = fe.dofs.size(), m = Index(inputs.size()), p = Index(outputs.size());
  SecondOrderSystem system;
  system.M = fe.M;
  system.K = fe.K;
  system.C = fe.C + damping.alpha * fe.M + damping.beta * fe.K;
  system.F.resize(n, m);
  for (Index j = 0; j < m; ++j) {
    const InputSpec& in = inputs[std::size_t(j)];
    system.F.col(j) = detail::for_spec(fmt::format("input '{}'", to_string(in)),
                                       [&] { return fe_input(fe, in); });
  }
  system.input_names = detail::signal_names(inputs);
  Eigen::MatrixXd rows(p, n), seen(p, m);
  for (Index i = 0; i < p; ++i) {
    const OutputSpec& out = outputs[std::size_t(i)];
    detail::for_spec(fmt::format("output '{}'", to_string(out)), [&] {
      rows.row(i) = Eigen::VectorXd(fe.dofs.functional(out.dof)).transpose();
      seen.row(i) = fe_base_seen(fe, inputs, out);
      return 0;
    });
  }
  set_outputs(system, outputs, rows, seen);
  check(system);
  return system;
}

SecondOrderSystem second_order_model(const ModalModel& modal, const std::vector<InputSpec>& inputs,
                                     const std::vector<OutputSpec>& outputs,
                                     const ModalDamping& damping) {
  check_plant_specs(inputs, outputs);
  SecondOrderSystem system;
  system.M = diagonal(Eigen::VectorXd::Ones(modal.modes()));
  system.K = diagonal(modal.omega().array().square().matrix());
  system.C = diagonal(damping.two_zeta_omega(modal.omega()));
  system.F = detail::modal_input_rows(modal, inputs);
  system.input_names = detail::signal_names(inputs);
  set_outputs(system, outputs, detail::modal_output_rows(modal, outputs),
              detail::base_motion_seen(modal, inputs, outputs));
  check(system);
  return system;
}

}  // namespace quell
