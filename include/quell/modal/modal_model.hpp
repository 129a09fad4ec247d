// ModalModel: natural frequencies and mass-normalized mode rows at named DOFs — what a modal
// state-space model (thesis section 3.3, eqs. 3-32 to 3-35) needs, whether the modes come from
// quell's FE model (modal_analysis.hpp) or from an imported table (thesis Appendix J).
//
//   ModalModel m(omega, {"tip:uy", "link1@L/6:rz"}, rows);   // rows: 2 × modes
//   m.row("tip:uy")  // the tip displacement of every mode (C of the thesis's eq. 3-35)
//
// For base excitation a model may carry participation factors Γ_d = Zᵀ M r_d per base direction
// d (participation.hpp computes them from an FE solution; a modal table may carry them as a
// column): m.with_participation("uy", gamma).participation("uy").
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace quell {

class ModalModel {
 public:
  // omega: natural frequencies [rad/s], ascending, finite, ≥ 0, rigid-body modes exactly 0.
  // dofs: names of the DOFs (non-empty, unique). rows: dofs.size() × omega.size(), entry (i, k)
  // = mass-normalized mode k at DOF i (finite). Throws InvalidArgument naming the offending
  // argument, expected and found.
  ModalModel(Eigen::VectorXd omega, std::vector<std::string> dofs, Eigen::MatrixXd rows);

  const Eigen::VectorXd& omega() const { return omega_; }
  Eigen::VectorXd frequencies_hz() const;
  const std::vector<std::string>& dofs() const { return dofs_; }
  const Eigen::MatrixXd& rows() const { return rows_; }
  Eigen::Index modes() const { return omega_.size(); }
  // Number of rigid-body modes (omega exactly 0); they come first.
  Eigen::Index rigid_modes() const { return rigid_; }

  // Position of a DOF; throws InvalidArgument naming the valid DOFs.
  Eigen::Index dof_index(std::string_view dof) const;
  // The DOF's row over all modes.
  Eigen::RowVectorXd row(std::string_view dof) const { return rows_.row(dof_index(dof)); }

  // A copy with the participation factors Γ_d (1 × modes, finite) of base direction
  // `direction` (ux, uy or uz) attached, replacing any earlier ones of that direction. Throws
  // InvalidArgument naming the direction and the expected and found size.
  ModalModel with_participation(std::string direction, Eigen::RowVectorXd gamma) const;
  // The participation factors of `direction`; throws InvalidArgument naming the directions the
  // model carries.
  const Eigen::RowVectorXd& participation(std::string_view direction) const;
  bool has_participation(std::string_view direction) const;
  // Every attached direction → Γ_d.
  const std::map<std::string, Eigen::RowVectorXd, std::less<>>& participations() const {
    return participation_;
  }

  // The rigid base translation in `direction` (ux, uy, uz) seen at DOF `dof`: 1 when the DOF's
  // address ends in that component (`tip:uy` for uy), 0 for another component (`tip:ux`,
  // `link1@L/6:rz`). Throws InvalidArgument when the name carries no component (a modal-table
  // column such as `tip_disp`: name it `tip:uy=tip_disp` to import it as a DOF address).
  double base_motion(std::string_view direction, std::string_view dof) const;

 private:
  Eigen::VectorXd omega_;
  std::vector<std::string> dofs_;
  Eigen::MatrixXd rows_;
  Eigen::Index rigid_ = 0;
  std::map<std::string, Eigen::RowVectorXd, std::less<>> participation_;
};

}  // namespace quell
