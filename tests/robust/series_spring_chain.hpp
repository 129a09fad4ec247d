// The test system of the robust-stability tests (tests/robust, tests/cli): unit masses in a chain
// ground–k₀–m₀–k₀₁–m₁–k₁₂–m₂, Rayleigh damping C = 0.05 M + 2e-3 K, a force at m₂ and its
// position as the output. Under positive position feedback u = g x₂ it is stable while the
// springs in series are stiffer than g (Thomson–Tait: M, C > 0), i.e. for
// k₀ > series_spring_critical_k0(g) = 1/(1/g − 1/k₀₁ − 1/k₁₂) (k₀₁ = 200 unless given: the
// model arrays' non-affine variable).
#pragma once

#include "quell/linalg/types.hpp"
#include "quell/lti/second_order_system.hpp"

namespace quell::testing {

inline constexpr double kChainK01 = 200.0, kChainK12 = 150.0;

inline double series_spring_critical_k0(double gain, double k01 = kChainK01) {
  return 1.0 / (1.0 / gain - 1.0 / k01 - 1.0 / kChainK12);
}

inline SecondOrderSystem series_spring_chain(double k0, double k01 = kChainK01) {
  Matrix K(3, 3);
  K << k0 + k01, -k01, 0.0, -k01, k01 + kChainK12, -kChainK12, 0.0, -kChainK12, kChainK12;
  const Matrix M = Matrix::Identity(3, 3);
  SecondOrderSystem s;
  s.M = M.sparseView();
  s.K = K.sparseView();
  s.C = Matrix(0.05 * M + 2e-3 * K).sparseView();
  s.F = Vector::Unit(3, 2);
  s.Cd = Vector::Unit(3, 2).transpose();
  s.Cv = s.Ca = Matrix::Zero(1, 3);
  s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(1, 1);
  s.input_names = {"f"};
  s.output_names = {"x2"};
  return s;
}

// The same chain with the force at m₂ and its position twice: inputs [d; u], outputs [e; y] (a
// channel d → e beside the loop u ← y).
inline SecondOrderSystem series_spring_chain_with_channel(double k0, double k01 = kChainK01) {
  SecondOrderSystem s = series_spring_chain(k0, k01);
  s.F = Matrix(s.F.replicate(1, 2));
  s.Cd = Matrix(s.Cd.replicate(2, 1));
  s.Cv = s.Ca = Matrix::Zero(2, 3);
  s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(2, 2);
  s.input_names = {"d", "u"};
  s.output_names = {"e", "y"};
  return s;
}

}  // namespace quell::testing
