// A structural model with uncertain real parameters that enter its mass, damping or stiffness
// matrix affinely, as the exact LFT P–Δ, Δ = diag(δᵢ I_rᵢ), δᵢ ∈ [−1, 1] (Zhou, Doyle & Glover,
// "Robust and Optimal Control", 1996, §10.2; the repetition rᵢ is the rank of the parameter's
// pattern, Packard & Doyle 1993 §2): M(p) = M₀ + Σ (pᵢ − pᵢ⁰)·Eᵢ for masses, C(p) and K(p) likewise
// for dampers and stiffnesses, written as a feedback of δᵢ through Eᵢ = Uᵢ Wᵢᵀ — not a fit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/second_order_system.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/block_structure.hpp"
#include "quell/robust/loop_delay.hpp"
#include "quell/robust/uncertain_parameter.hpp"

namespace quell {

// `input`: an actuator's gain, a factor on one input's column of F.
enum class AffineTarget { mass, damping, stiffness, input };

// A parameter and the pattern E (n×n, symmetric) of its entry: the matrix named by `target`
// is its nominal plus (p − nominal)·E. For target `input` (no pattern) the plant input `input`
// (0-based) has the gain p relative to the model's: F(p) = F + (p/p⁰ − 1)·F e_j e_jᵀ, p⁰ the
// nominal (≠ 0), rank 1.
struct AffineParameter {
  UncertainParameter parameter;
  AffineTarget target = AffineTarget::stiffness;
  Matrix pattern;
  Eigen::Index input = -1;  // target input: the plant input j
};

// A lumped mass p on the DOFs (0-based; one per direction of a point): E = Σ eᵢ eᵢᵀ, rank the
// number of DOFs.
AffineParameter lumped_mass(UncertainParameter parameter, const std::vector<Eigen::Index>& dofs,
                            Eigen::Index n);
// A spring of stiffness p between DOFs a and b (b = −1: to ground): E = (e_a − e_b)(e_a − e_b)ᵀ,
// rank 1.
AffineParameter spring(UncertainParameter parameter, Eigen::Index a, Eigen::Index b,
                       Eigen::Index n);

// The gain p of plant input `input` relative to the model's (an actuator's gain or torque
// constant, nominal 1 for the model's own): the input's column of F times p/p⁰. Checked by
// uncertain_second_order (the input in range, a nominal ≠ 0).
AffineParameter actuator_gain(UncertainParameter parameter, Eigen::Index input);

struct UncertainModel {
  // Inputs [w; u], outputs [z; y], states [q; q̇] (then one per delay channel); Δ = 0 is every
  // parameter at its range's centre and no delay, δᵢ = parameters[i].normalized(pᵢ) its value
  // pᵢ. w and z hold the real parameters' channels first (rᵢ each, in order), then one channel
  // per input of each delay (in order of `delays`, then of its inputs).
  StateSpace P;
  std::vector<UncertainParameter> parameters;
  std::vector<int> repetitions;  // rᵢ, the rank of each pattern
  std::vector<LoopDelay> delays;

  BlockStructure blocks() const;  // "-r₁,0;-r₂,0;…" for mussv, then "1,1" per delay channel
  Eigen::Index perturbation_size() const;  // Σ rᵢ + delay_channels()
  Eigen::Index delay_channels() const;     // Σ over delays of their inputs
};

// The values of instantiate, usample and the analyses' worst cases: one per parameter (physical
// units), then one delay θ (s) per delay channel, in the order of the model's channels.
// value_names gives their names: the parameter's, then the delay's name, followed by "[name]"
// (P's name for the input, e.g. "delay[tau1]") when that delay has more than one input, or
// "[k]" (its 0-based plant input) when P's inputs have the default names u1….
std::vector<std::string> value_names(const UncertainModel& model);

// The model with the delay's channels added to P (after its existing channels): the inputs
// `delay.inputs` of the plant become (1 + W(s)·Δⱼ)·uᵢ, W = delay_cover(delay.max_delay), a new
// channel zⱼ = W uᵢ, wⱼ = Δⱼ zⱼ added to uᵢ each, and one state of W each. P's signal names, if
// it has its own, are kept (the channels named "{name}:w{j}", "{name}:z{j}"). Any model, also one
// without real parameters (UncertainModel{.P = G}). Throws InvalidArgument naming the delay for an
// empty name or one already used, a max_delay not finite and > 0, no inputs, an input twice or one
// that is not a plant input.
UncertainModel add_loop_delay(const UncertainModel& model, LoopDelay delay);

// The LFT of M q̈ + C q̇ + K q = F u, y = Cd q + Cv q̇ + Ca q̈ (the system's M, C, K and F at the
// nominal values) for the parameters (none: P is the system itself, for add_loop_delay). Throws
// InvalidArgument (check(system)) for a bad system, one with base-motion outputs, a pattern that
// is not n×n symmetric or is zero, an actuator gain of an input the system does not have or of
// nominal 0, or a mass matrix singular at the centre of the ranges.
UncertainModel uncertain_second_order(const SecondOrderSystem& system,
                                      const std::vector<AffineParameter>& parameters);

// The order of the Padé approximants (quell::pade) that realize the delays of instantiate and
// evaluate: their phase error |ωθ + ∠R(jω)| stays below 4.5e-6 rad for ωθ ≤ 2π (order 6:
// 1.8e-3; measured on 2000 points): the loop's phase is the delay's to that accuracy wherever
// ωθ ≤ 2π, and all-pass beyond.
inline constexpr int kDelayPadeOrder = 8;

// Fu(P, Δ) at physical values (inside the ranges; the values as value_names lists them), each
// delay channel's θ ∈ [0, max_delay] realized as the Padé approximant of e^{−sθ} on its plant
// input: the plant u → y. Throws InvalidArgument for a wrong count or a value outside its range
// (naming it).
StateSpace instantiate(const UncertainModel& model, const std::vector<double>& values);

// instantiate at any values (outside the ranges too, δ beyond [−1, 1]; delays ≥ 0): the plant of
// the values that robstab's margin or monte_carlo's scale reach. Throws InvalidArgument for a
// wrong count or a negative or non-finite delay; as upper_lft for an ill-posed loop.
StateSpace evaluate(const UncertainModel& model, const std::vector<double>& values);

// Δ = diag(δᵢ I_rᵢ, 0), δᵢ = parameters[i].normalized(values[i]), for any values (outside the
// ranges too, δ beyond [−1, 1]), zero on the delay channels: Fu(P, Δ) is the plant at those
// parameter values without delay. Throws InvalidArgument for a wrong count.
Matrix perturbation(const UncertainModel& model, const std::vector<double>& values);

// The values of the nominal plant, as value_names lists them: each parameter's nominal, then no
// delay (θ = 0) on each delay channel.
std::vector<double> nominal_values(const UncertainModel& model);

// True when every parameter's nominal is its range's centre (|δ| of the nominal ≤ 1e-12, the
// rounding of uncertain_percent's ends): the ranges then grow about the nominals as about the
// centres (robstab's one-sweep case).
bool nominals_centred(const UncertainModel& model);

// `count` sets of values drawn from a generator seeded with `seed` (MATLAB usample): each
// parameter uniformly in its range, then one delay per LoopDelay uniformly in [0, max_delay]
// (the same at each of its inputs: one loop delay). instantiate() of each is a plant of the
// family.
std::vector<std::vector<double>> usample(const UncertainModel& model, int count,
                                         std::uint64_t seed);

}  // namespace quell
