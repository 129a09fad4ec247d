// The thesis 5-DOF arm (Appendix M, fivedof_modes.csv) with issue 19's uncertainty, for the robust
// tests and benchmarks, in the mass-normalized modal coordinates of the table:
// - an end-effector payload of 0–2 kg: a lumped mass at dof3, the end effector's only DOF in the
//   table (vertical), the pattern φ φᵀ with φ the dof3 row (the 2L2JM's mass-at-an-output form);
// - the frequencies of chosen modes ±5 %: ω² ∈ [(0.95 ω)², (1.05 ω)²], the pattern eᵢ eᵢᵀ on K;
// - their damping ratios ζ ∈ [5e-5, 0.02] (nominal 5e-5, thesis section 3.8): the pattern
//   2ωᵢ eᵢ eᵢᵀ on C (ζ relative to the nominal ω);
// - a loop delay up to τ on both joint moments: u' = (1 + W_τ δ) u, δ complex, |W_τ| covering
//   e^{−jωθ} − 1 for θ ≤ τ (quell::delay_cover), as one repeated complex scalar (one delay).
// The output is the tip relative to the base, dof3 − dof1 (docs/hinf-designs.md). Mode 1, the
// free-base translation (ω = 0), is removed exactly: K and C have zero columns for it, so its
// states q₁, q̇₁ feed no other state, and no output sees them (the relative tip's entry is
// 0.11 − 0.11 = 0, the payload's z is a row of q̈, which does not depend on q₁, q̇₁).
// Header-only: the user links quell::robust.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell_test/thesis_models.hpp"

namespace quell::testing {

inline constexpr double kFiveDofPayload = 2.0;        // kg, the upper end of the range
inline constexpr double kFiveDofFrequency = 5.0;      // % of each chosen mode's ω
inline constexpr double kFiveDofZetaLow = 5e-5;       // the thesis's ζ, nominal
inline constexpr double kFiveDofZetaHigh = 0.02;      // the range's upper end
inline constexpr double kFiveDofMaxDelay = 2e-3;      // s, the loop delay's upper end
inline constexpr Eigen::Index kFiveDofAllModes = 30;  // the full-order plant (58 states)

struct FiveDofUncertainty {
  bool payload = true;
  std::vector<Eigen::Index> frequency_modes;  // mode numbers of the table (2 = 0.79 rad/s, …)
  std::vector<Eigen::Index> damping_modes;
};

// The parameters of the 5-DOF analyses and the μ design (docs/robust.md "5-DOF arm" says why
// these modes).
inline const FiveDofUncertainty kFiveDofUncertainty{
    .payload = true, .frequency_modes = {3, 4}, .damping_modes = {3, 4}};

// The second-order arm over the first `modes` modes with the outputs [e; y], e = y = the relative
// tip (the rows of dof3 and dof1, named e and tip_rel, replaced by their difference).
inline SecondOrderSystem five_dof_relative(Eigen::Index modes) {
  SecondOrderSystem arm = five_dof_second_order(modes, {"e=dof3", "tip_rel=dof1"});
  const Matrix relative = arm.Cd.row(0) - arm.Cd.row(1);
  arm.Cd.row(0) = relative;
  arm.Cd.row(1) = relative;
  return arm;
}

// The patterns of the uncertainty on `arm` (five_dof_relative), φ the absolute tip row.
inline std::vector<AffineParameter> five_dof_parameters(const SecondOrderSystem& arm,
                                                        const Matrix& phi,
                                                        const FiveDofUncertainty& u) {
  std::vector<AffineParameter> parameters;
  if (u.payload)
    parameters.push_back({.parameter = uncertain_range("payload", 0.0, 0.0, kFiveDofPayload),
                          .target = AffineTarget::mass,
                          .pattern = phi.transpose() * phi});
  const auto unit = [&](Eigen::Index mode) {
    const Vector e = Vector::Unit(arm.n(), mode - 1);
    return Matrix(e * e.transpose());
  };
  for (const Eigen::Index mode : u.frequency_modes)
    require(mode >= 2 && mode <= arm.n(), "five_dof_parameters: mode {} is not in 2..{}", mode,
            arm.n());
  for (const Eigen::Index mode : u.damping_modes)
    require(mode >= 2 && mode <= arm.n(), "five_dof_parameters: mode {} is not in 2..{}", mode,
            arm.n());
  for (const Eigen::Index mode : u.frequency_modes) {
    const double w2 = arm.K.coeff(mode - 1, mode - 1), f = kFiveDofFrequency / 100.0;
    parameters.push_back(
        {.parameter = uncertain_range(fmt::format("w{}^2", mode), w2, (1 - f) * (1 - f) * w2,
                                      (1 + f) * (1 + f) * w2),
         .target = AffineTarget::stiffness,
         .pattern = unit(mode)});
  }
  for (const Eigen::Index mode : u.damping_modes) {
    const double w = std::sqrt(arm.K.coeff(mode - 1, mode - 1));
    parameters.push_back({.parameter = uncertain_range(fmt::format("zeta{}", mode), kFiveDofZetaLow,
                                                       kFiveDofZetaLow, kFiveDofZetaHigh),
                          .target = AffineTarget::damping,
                          .pattern = 2.0 * w * unit(mode)});
  }
  return parameters;
}

// The state-space model without the states `drop` (as the LFT's states [q; q̇]): exact when
// they feed no other state and no output, which is required.
inline StateSpace without_states(const StateSpace& P, const std::vector<Eigen::Index>& drop) {
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < P.nx(); ++i)
    if (std::find(drop.begin(), drop.end(), i) == drop.end()) keep.push_back(i);
  for (const Eigen::Index i : drop) {
    require(P.A()(keep, {i}).isZero(0.0) && P.C().col(i).isZero(0.0),
            "without_states: state {} feeds the others or an output", i);
  }
  return StateSpace(P.A()(keep, keep), P.B()(keep, Eigen::all), P.C()(Eigen::all, keep), P.D());
}

// The uncertain arm over the first `modes` modes, inputs [w; d; m2; m3], outputs [z; e; y], the
// rigid translation's states removed (2·modes − 2 states).
inline UncertainModel uncertain_five_dof(Eigen::Index modes, const FiveDofUncertainty& u) {
  const SecondOrderSystem arm = five_dof_relative(modes);
  const Matrix phi = five_dof_second_order(modes, {"tip=dof3"}).Cd;
  UncertainModel model = uncertain_second_order(arm, five_dof_parameters(arm, phi, u));
  model.P = without_states(model.P, {0, modes});
  return model;
}

// The loop delay of at most τ on both joint moments, the last two plant inputs of `arm`
// (quell::add_loop_delay): inputs [w; w_τ; d; u], outputs [z; z_τ; e; y]. The analyses take
// its Δ as one repeated complex scalar "2,0" after the parameters' blocks (the one delay of the
// loop on both moments) rather than add_loop_delay's "1,1;1,1".
inline UncertainModel with_moment_delay(const UncertainModel& arm, double tau) {
  const Eigen::Index nu = arm.P.nu() - arm.perturbation_size();
  return add_loop_delay(arm, {.name = "delay", .max_delay = tau, .inputs = {nu - 2, nu - 1}});
}

}  // namespace quell::testing
