// Damping of a modal model: one ratio ζ for every mode, a ratio per mode, or Rayleigh damping
// C = α M + β K, i.e. 2ζᵢωᵢ = α + β ωᵢ² (Chopra, Dynamics of Structures, 11.4).
#pragma once

#include <Eigen/Core>
#include <variant>

namespace quell {

struct RayleighDamping {
  double alpha = 0.0;  // mass-proportional [1/s]
  double beta = 0.0;   // stiffness-proportional [s]
};

class ModalDamping {
 public:
  // ζ ≥ 0 and finite for every mode (thesis: 5e-5). Throws InvalidArgument.
  static ModalDamping uniform(double zeta);
  // One ζᵢ ≥ 0 per mode, as many as the model's modes (checked by two_zeta_omega).
  static ModalDamping per_mode(Eigen::VectorXd zeta);
  // α, β ≥ 0 and finite. Note that α > 0 damps rigid-body modes (2ζω = α at ω = 0).
  static ModalDamping rayleigh(RayleighDamping coefficients);

  // The A-matrix damping entries 2ζᵢωᵢ for natural frequencies `omega` [rad/s]. Throws
  // InvalidArgument when a per-mode vector has the wrong length.
  Eigen::VectorXd two_zeta_omega(const Eigen::VectorXd& omega) const;

 private:
  std::variant<double, Eigen::VectorXd, RayleighDamping> value_;
};

}  // namespace quell
