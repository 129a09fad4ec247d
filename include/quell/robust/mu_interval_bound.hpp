// A μ upper bound certified over every frequency ω ∈ [0, ∞), not on a grid: the axis covered by
// intervals, each bounded by one μ problem whose size does not grow with M's states (Ferreres &
// Biannic, "Reliable computation of the robustness margin for uncertain systems", Int. J. Control
// 74, 2001, for the frequency as a real uncertainty; Roos & Biannic, "Efficient computation of a
// guaranteed stability domain for a high-order parametric system", ACC 2010, for the modal split
// into the few modes near the interval and the rest).
//
// The modal form. A balanced (D⁻¹AD, D of powers of two: the same M exactly, LAPACK DGEBAL),
// then A = V Λ V⁻¹ (eigenvectors V, scaled so that each mode's ‖cₖ‖ = ‖bₖ‖), so
//   M(s) = D + Σₖ cₖ bₖᵀ / (s − λₖ) + (the error of the computed V),
// cₖ the columns of C V, bₖᵀ the rows of V⁻¹B. The computed V is exact for Λ + Γ, Γ = V⁻¹(AV − VΛ)
// (formed once, to its own rounding; γ = ‖Γ‖_F: the eigenvectors' condition shows up there,
// 1.8e-6 on the 5-DOF arm's 73-state loop, cond(V) 5e3); with R = (sI − Λ)⁻¹
// diagonal, (sI − Λ − Γ)⁻¹ − R = R Γ (I − R Γ)⁻¹ R, so the error is at most
//   ‖Ĉ R‖ γ ‖R B̂‖ / (1 − γ ‖R‖),
// with |Rₖₖ| ≤ 1/distₖ over an interval (distₖ the distance from λₖ to the segment jω ∈ [ω₀ − r,
// ω₀ + r]); it is added to ε below.
//
// The ε ball. For |ω − ω₀| ≤ r, 1/(jω − λ) − 1/(jω₀ − λ) = −j(ω − ω₀) / ((jω − λ)(jω₀ − λ)), of
// modulus at most eₖ = r / (dₖ distₖ), dₖ = |jω₀ − λₖ|. So the far modes' change is
// E = Ĉ_f Φ B̂_f with Φ diagonal, |Φₖₖ| ≤ eₖ, and writing Φ = diag(√e) U diag(√e), |Uₖₖ| ≤ 1,
//   ‖E‖₂ ≤ ε = ‖Ĉ_f diag(√e)‖₂ ‖diag(√e) B̂_f‖₂   (≤ Σ eₖ‖cₖ‖‖bₖ‖, the triangle inequality).
// (The same as the resolvent identity (jωI − A)⁻¹ = R₀(I + j(ω − ω₀)R₀)⁻¹ gives,
// ε ≤ r‖C R₀‖‖R₀ B‖ / (1 − r‖R₀‖), but mode by mode and without the condition r‖R₀‖ < 1.)
// E is a full complex block of norm ≤ ε: M₀ + E = Fu([0, √ε I; √ε I, M₀], Δ_E), ‖Δ_E‖ ≤ 1.
//
// The near modes, exactly. The q ≤ near_modes modes of largest eₖ‖cₖ‖‖bₖ‖ among those with
// r ≥ 0.1·distₖ (the interval reaches their resonance) keep their exact dependence on ω = ω₀ + r δ,
// δ ∈ [−1, 1] real: with ρ = 1/(jω₀ − λ), 1/(jω − λ) = ρ/(1 + j r δ ρ) = ρ + (−j r ρ) δ (1 + j r δ
// ρ)⁻¹ ρ, the upper LFT of [−j r ρ, ρ bₖᵀ; −j r ρ cₖ, ρ cₖbₖᵀ] in δ (Ferreres & Biannic's M̃ = [−j r
// R₀, R₀B; −j r C R₀, M(jω₀)] restricted to one mode). The common δ of the near modes is relaxed to
// one real scalar per mode (a larger set: the bound stays valid).
//
// The test. With M₀ = M(jω₀) (every mode), one matrix N (q + Σr + Σc square-ish):
//   rows [near q; E Σr; Δ's Σc], columns [near q; E Σc; Δ's Σr],
//   N = [ diag(−j r ρₖ)   0        B_n  ]      B_n rows ρₖ bₖᵀ,
//       [ 0               0        √ε I ]      C_n columns −j r ρₖ cₖ,
//       [ C_n             √ε I     M₀   ],
// whose upper LFT in (δ₁…δ_q, Δ_E) contains M(jω) for every ω of the interval. By the main loop
// theorem (Zhou, Doyle & Glover 1996, Theorem 11.7), μ(diag(I, I, I/β) N) < 1 for the structure
// diag(δ₁…δ_q real, Δ_E full Σc×Σr, Δ) implies μ_Δ(M(jω)) < β on the whole interval. Its size is
// q + Σr + Σc whatever M's order: the cost of an interval is an O(n·(Σr + Σc)) assembly and one
// small μ upper bound (the last interval's scalings if they certify, else quell's D/G
// minimization, which also takes Δ's repeated scalars as they are).
//
// The cover. [0, Ω] by intervals left to right (an interval that certifies β doubles the next
// one's width, one that fails is halved, until the interval is tight and its own least β is
// taken); ω ≥ Ω by one tail, M(jω) = D + E with ‖E‖ ≤ the ε above over the ray, Ω grown until
// the tail certifies. Two passes: raises of at least 2× first, then from the largest own β found
// with raises of the tolerance; the lower complete bound of the two is returned.
#pragma once

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/block_structure.hpp"

namespace quell {

// ε of the interval [ω₀ − r, ω₀ + r] (rad/s) with every mode in the ball: σ̄(M(jω) − M(jω₀)) ≤ ε
// for every ω in it (see above; inf if the interval reaches a pole of M's computed modal form
// within the error of its eigenvectors). Throws InvalidArgument if ω₀ or r is negative or not
// finite, or M is discrete.
double frequency_interval_radius(const StateSpace& M, double w0, double r);

struct MuIntervalOptions {
  // The starting β (μ), typically the peak of the upper bound on a grid (0: none known); it is
  // raised where an interval that has shrunk to `tight_ratio` cannot certify it.
  double start = 0.0;
  // The relative slack of β over an interval's own bound when β has to be raised.
  double tolerance = 1e-3;
  // An interval is not split below r ≤ tight_ratio · distₖ for every mode (M varies by a
  // relative O(tight_ratio) over it): its own least β is computed and taken.
  double tight_ratio = 1e-3;
  // The modes treated exactly per interval (the rest through the ε ball).
  int near_modes = 2;
  // The most μ bounds, both passes together; the cover stops there (certified_to).
  int max_evaluations = 20000;
};

struct MuIntervalCertificate {
  double bound = 0.0;  // μ_Δ(M(jω)) ≤ bound for every ω in [0, certified_to]
  // rad/s; inf: the whole axis. Below inf the cover ran out of evaluations (or met an interval
  // no β certifies) and nothing is certified beyond it.
  double certified_to = 0.0;
  bool complete() const;
  int intervals = 0;    // in the cover (both passes), the tail counted as one
  int evaluations = 0;  // μ upper bounds computed
  // rad/s: the interval that set `bound` (where the certificate failed hardest; the lower bound
  // looks there), worst_to inf for the tail; both 0 if the bound is the start.
  double worst_from = 0.0, worst_to = 0.0;
};

// Certifies sup_ω μ_Δ(M(jω)) ≤ bound over ω ∈ [0, ∞) for a stable, continuous-time M (Σc outputs
// and Σr inputs for the structure), as above. Throws InvalidArgument if M does not fit the
// structure, is discrete or unstable, or an option is out of range.
MuIntervalCertificate mu_interval_bound(const StateSpace& M, const BlockStructure& blocks,
                                        const MuIntervalOptions& options = {});

}  // namespace quell
