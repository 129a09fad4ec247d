// Hankel singular values and the balanced realization of a stable model (MATLAB hsvd, balreal),
// by the square-root method.
//
//   const BalancedRealization bal = balreal(sys);
//   bal.hsv          // σ₁ ≥ σ₂ ≥ … > 0
//   bal.sys          // Ã = T⁻¹AT, B̃ = T⁻¹B, C̃ = CT: both Gramians equal diag(σ)
#pragma once

#include "quell/analysis/gram.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

struct BalancedRealization {
  StateSpace sys;      // the balanced model, states ordered by hsv (descending), named b1..bn;
                       // signals (names, input groups) as the input model
  Vector hsv;          // Hankel singular values, descending
  Matrix T;            // x = T x̃
  Matrix Tinv;         // x̃ = T⁻¹ x
  Vector wc_diagonal;  // diag(Wc) of the input model (thesis Figs 3.9, 3.12, 3.15)
  Vector wo_diagonal;  // diag(Wo) of the input model
  Vector balanced_wc_diagonal;  // diag(T⁻¹ Wc T⁻ᵀ), computed (equal to hsv up to rounding)
  Vector balanced_wo_diagonal;  // diag(Tᵀ Wo T), computed
  // max over i, j of |(T⁻¹WcT⁻ᵀ − Σ)ᵢⱼ| and |(TᵀWoT − Σ)ᵢⱼ|, each divided by √(σᵢσⱼ): how far the
  // computed realization is from balanced (≈ 1e-12 on the thesis models).
  double balance_error = 0.0;
};

// Hankel singular values of a stable model, descending (MATLAB hsvd). The Gramians come from
// quell::gram (method: its modal O(n²) path for a block-diagonal A). Throws InvalidArgument when
// sys is not stable (split off rigid modes first: quell::rigid_split). Discrete models:
// the Gramians of the Stein equations.
Vector hsvd(const StateSpace& sys, GramMethod method = GramMethod::automatic);

// The `count` leading Hankel singular values (0 ≤ count ≤ nx), descending: on a modal A of at
// least kLeadingHsvMinStates states (balred.hpp) by the Krylov method of balred's leading path,
// O(n²) instead of the O(n³) of all n values, else (or when the Krylov method misses its
// tolerance) the head of hsvd. Throws as hsvd, and InvalidArgument for a count outside 0..nx.
Vector hsvd(const StateSpace& sys, Eigen::Index count, GramMethod method = GramMethod::automatic);

// Hankel singular values at or below n·eps·σ₁ count as 0: their states are uncontrollable or
// unobservable to rounding.
//
// Balanced realization (Laub, Heath, Paige & Ward 1987; Tombs & Laub 1987). Throws as hsvd, and
// NumericalError when a Hankel singular value is 0 (the model is not minimal: use
// minimal_balreal).
BalancedRealization balreal(const StateSpace& sys, GramMethod method = GramMethod::automatic);

// The balanced realization of the minimal part: only the states with σ > n·eps·σ₁ (hsv keeps all
// n values; T is n×k, Tinv k×n). Dropping states with σ = 0 leaves the transfer function and the
// DC gain unchanged, so the thesis models whose rounded mode rows make some modes uncontrollable
// or unobservable (the 5-DOF arm) can be reduced. Throws as hsvd.
BalancedRealization minimal_balreal(const StateSpace& sys,
                                    GramMethod method = GramMethod::automatic);

}  // namespace quell
