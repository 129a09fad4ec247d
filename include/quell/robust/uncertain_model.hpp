// A structural model with uncertain real parameters that enter its mass, damping or stiffness
// matrix affinely, as the exact LFT P–Δ, Δ = diag(δᵢ I_rᵢ), δᵢ ∈ [−1, 1] (Zhou, Doyle & Glover,
// "Robust and Optimal Control", 1996, §10.2; the repetition rᵢ is the rank of the parameter's
// pattern, Packard & Doyle 1993 §2): M(p) = M₀ + Σ (pᵢ − pᵢ⁰)·Eᵢ for masses, C(p) and K(p) likewise
// for dampers and stiffnesses, written as a feedback of δᵢ through Eᵢ = Uᵢ Wᵢᵀ — not a fit.
#pragma once

#include <cstdint>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/second_order_system.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/block_structure.hpp"
#include "quell/robust/uncertain_parameter.hpp"

namespace quell {

enum class AffineTarget { mass, damping, stiffness };

// A parameter and the pattern E (n×n, symmetric) of its entry: the matrix named by `target`
// is its nominal plus (p − nominal)·E.
struct AffineParameter {
  UncertainParameter parameter;
  AffineTarget target = AffineTarget::stiffness;
  Matrix pattern;
};

// A lumped mass p on the DOFs (0-based; one per direction of a point): E = Σ eᵢ eᵢᵀ, rank the
// number of DOFs.
AffineParameter lumped_mass(UncertainParameter parameter, const std::vector<Eigen::Index>& dofs,
                            Eigen::Index n);
// A spring of stiffness p between DOFs a and b (b = −1: to ground): E = (e_a − e_b)(e_a − e_b)ᵀ,
// rank 1.
AffineParameter spring(UncertainParameter parameter, Eigen::Index a, Eigen::Index b,
                       Eigen::Index n);

struct UncertainModel {
  // Inputs [w; u], outputs [z; y], states [q; q̇]; Δ = 0 is every parameter at its range's
  // centre, δᵢ = parameters[i].normalized(pᵢ) its value pᵢ.
  StateSpace P;
  std::vector<UncertainParameter> parameters;
  std::vector<int> repetitions;  // rᵢ, the rank of each pattern

  BlockStructure blocks() const;           // "-r₁,0;-r₂,0;…" for mussv
  Eigen::Index perturbation_size() const;  // Σ rᵢ
};

// The LFT of M q̈ + C q̇ + K q = F u, y = Cd q + Cv q̇ + Ca q̈ (the system's M, C and K at the
// nominal values) for the parameters. Throws InvalidArgument (check(system)) for a bad system,
// one with base-motion outputs, no parameters, a pattern that is not n×n symmetric or is zero, or
// a mass matrix singular at the centre of the ranges.
UncertainModel uncertain_second_order(const SecondOrderSystem& system,
                                      const std::vector<AffineParameter>& parameters);

// Fu(P, Δ) at physical values (one per parameter, inside the ranges): the plant u → y.
// Throws InvalidArgument for a wrong count or a value outside its range (naming it).
StateSpace instantiate(const UncertainModel& model, const std::vector<double>& values);

// Δ = diag(δᵢ I_rᵢ), δᵢ = parameters[i].normalized(values[i]), for any values (outside the
// ranges too, δ beyond [−1, 1]): Fu(P, Δ) is the plant at those values. Throws InvalidArgument
// for a wrong count.
Matrix perturbation(const UncertainModel& model, const std::vector<double>& values);

// `count` sets of values drawn uniformly in the ranges from a generator seeded with `seed`
// (MATLAB usample): instantiate() of each is a plant of the family.
std::vector<std::vector<double>> usample(const UncertainModel& model, int count,
                                         std::uint64_t seed);

}  // namespace quell
