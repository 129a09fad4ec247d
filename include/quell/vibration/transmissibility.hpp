// Displacement transmissibility (thesis section 2.2, after Rao, Mechanical Vibrations, 3.6): the
// ratio of the end-effector's to the base's displacement amplitude, in closed form for the
// single-degree-of-freedom oscillator (thesis eq. 2-6), from the frequency response of a model
// with a base-motion input (harmonic, thesis Fig. 2.5) and from time series under random base
// motion (√(PSD_EE / PSD_base), thesis eq. 2-7 and Appendix F, and the H1 estimate).
//
//   const StateSpace plant = read_model("plant.mat");   // quell ss ... --inputs ab=base(uy)
//   const auto h = harmonic_transmissibility(plant, "ab", "tip", logspace_hz(0.1, 100, 1000));
//   const TimeSeries b = uniform_noise(0.01, {.fs = 200, .duration = 10});
//   const TimeSeries y = simulate_base_motion(plant, "ab", "tip", b);
//   const auto r = random_transmissibility(y.values().col(0), y.values().col(1), {.fs = 200});
//
// The base input of a quell model is an enforced base ACCELERATION a_b (docs/modal-state-space.md):
// quell ss writes, for a base(DIR) input NAME seen by an absolute displacement output, the
// base states NAME_x, NAME_v with ẋ_b = v_b, v̇_b = a_b. Those states are how the functions here
// recognize a base input ("a model without a base input" is one without them).
#pragma once

#include <string_view>

#include "quell/lti/state_space.hpp"
#include "quell/lti/time_series.hpp"
#include "quell/signal/welch.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell {

// Thesis eq. 2-6 (Rao eq. 3.68): T(r, ζ) = √((1 + (2ζr)²) / ((1 − r²)² + (2ζr)²)), r = ω/ωₙ,
// for a mass on a spring and a viscous damper to a moving base. Throws InvalidArgument for r < 0,
// ζ < 0 or either not finite.
double sdof_transmissibility(double r, double zeta);

// The r at which eq. 2-6 peaks: dT/dr = 0 gives r² = (√(1 + 8ζ²) − 1)/(4ζ²), i.e.
// r = √(√(1 + 8ζ²) − 1)/(2ζ) (→ 1 as ζ → 0; slightly below 1, unlike the displacement response's
// √(1 − 2ζ²)). Throws InvalidArgument unless 0 < ζ finite.
double sdof_transmissibility_peak_ratio(double zeta);

// The model from the base DISPLACEMENT x_b to the displacement output `output`, for the base-
// acceleration input `base_input` of `sys` (continuous). With G(s) = c(sI − A)⁻¹b (+ d) the
// acceleration-to-output channel and a_b = s² x_b,
//   T(s) = s² c(sI − A)⁻¹ b = s·cb + cAb + cA²(sI − A)⁻¹ b     (s²(sI−A)⁻¹ = sI + A + A²(sI−A)⁻¹),
// proper because a displacement output has cb = 0 (C on the q rows, B on the q̇ rows) and d = 0:
// the model (A, b, cA², cAb). Its base states NAME_x, NAME_v are unobservable (cA² is 0 there)
// and drive nothing, and are removed exactly. The input is named NAME_x, the output `output`.
// Throws InvalidArgument naming the signal: an unknown input or output (with the valid names), no
// base states for the input (the model has no base input of that name), an output that is not a
// displacement (cb ≠ 0 or d ≠ 0: a velocity or an acceleration), a discrete model.
StateSpace base_displacement_model(const StateSpace& sys, std::string_view base_input,
                                   std::string_view output);

// n frequencies in Hz, logarithmically spaced from fmin to fmax (0 < fmin ≤ fmax, n ≥ 1).
Vector logspace_hz(double fmin, double fmax, Eigen::Index n);

struct TransmissibilityCurve {
  Vector f_hz;       // ascending, Hz
  Vector magnitude;  // |x_out / x_b|, dimensionless
};

// |x_out(jω)/x_b(jω)| at each f (> 0, Hz) for harmonic base motion: with x_b = X e^{jωt} the
// enforced acceleration is a_b = (jω)² X e^{jωt} = −ω² X e^{jωt}, so the output amplitude is
// |G(jω)|·ω²·|X| and T(ω) = ω²|G(jω)|, G the acceleration-to-output frequency response (freqresp
// of the SISO channel, Hessenberg once). Independent of the amplitude: a 1 cm base motion (thesis
// section 2.2) gives an output amplitude of 0.01·T m. Throws as base_displacement_model, and
// InvalidArgument for a frequency ≤ 0 or not finite.
TransmissibilityCurve harmonic_transmissibility(const StateSpace& sys, std::string_view base_input,
                                                std::string_view output, const Vector& f_hz);

// The response to a base displacement history: lsim of base_displacement_model on the first
// channel of `base_displacement` [m] (uniform grid), with `hold` between samples (foh: the base
// moves linearly between samples, as a transient FEA ramps an enforced displacement; zoh: it
// steps). Returns two channels: the base displacement (named as in the input) and the output.
// With foh the motion applied between samples has the samples' spectrum times sinc²(f/fs) (the
// triangle hold), so a transmissibility estimated from the samples is T(f)·sinc²(f/fs): −3.2 % at
// fs/10, −19 % at fs/4 (thesis Appendix F's 200 Hz up to 100 Hz: −59 % at the top). Sample at
// ≥ 10× the highest frequency of interest.
TimeSeries simulate_base_motion(const StateSpace& sys, std::string_view base_input,
                                std::string_view output, const TimeSeries& base_displacement,
                                InputHold hold = InputHold::foh);

struct RandomTransmissibility {
  Vector f_hz;
  Vector td;         // √(P_yy / P_xx): thesis eq. 2-7 (Appendix F)
  Vector h1;         // |P_xy / P_xx|: the H1 estimate (MATLAB tfestimate)
  Vector coherence;  // |P_xy|² / (P_xx P_yy) ∈ [0, 1]
};

// Transmissibility estimated from a base displacement x and the response y (equally long,
// sampled at options.fs): both means removed first as Appendix F (`Z = EE - mean(EE)`), then
// Welch with `options` (default: MATLAB pwelch's, as the thesis). Eq. 2-7 is biased upwards by
// any output noise uncorrelated with the base; H1 is not (it is biased down by input noise), and
// the coherence tells where either can be trusted. Frequencies where P_xx = 0 (the DC bin of a
// mean-removed signal, a band the excitation does not cover) are dropped. Throws InvalidArgument
// for different lengths, and as welch (fs ≤ 0, segment longer than the signal, ...).
RandomTransmissibility random_transmissibility(const Eigen::Ref<const Eigen::VectorXd>& x,
                                               const Eigen::Ref<const Eigen::VectorXd>& y,
                                               const WelchOptions& options);

}  // namespace quell
