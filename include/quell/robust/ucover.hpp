// The cover of a set of plants by one nominal and a complex full block with a scalar frequency
// weight (MATLAB ucover; Skogestad & Postlethwaite, "Multivariable Feedback Control", 2nd ed.
// 2005, §7.4 and §8.2: lumping a set of plants Π into unstructured uncertainty, l(ω) = max over
// Π of the relative error, W a rational weight with |W(jω)| ≥ l(ω)), W fitted as the D scales of
// D–K iteration are (SLICOT SB10YD, quell::fit_minimum_phase).
//
//   const UncertaintyCover c = ucover(reduced, {full}, {.kind = CoverKind::additive});
//   c.W          // stable, minimum phase, |W(jω)| ≥ σ̄(full − reduced) on c.frequency
//   const CoverPlant m = cover_plant(reduced, c);  // [w; u] → [z; y], Δ full complex
//   robstab(lft(m.P, K), m.blocks);                // K: u = K y
#pragma once

#include <string_view>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/block_structure.hpp"

namespace quell {

// How a member G of the set differs from the nominal G₀, ‖Δ‖∞ ≤ 1:
enum class CoverKind {
  additive,  // G = G₀ + W Δ                  (error G − G₀)
  input,  // G = G₀ (I + W Δ), at the input  (error G₀⁺ (G − G₀); G₀ of full column rank)
  output,  // G = (I + W Δ) G₀, at the output (error (G − G₀) G₀⁺; G₀ of full row rank)
};

const char* to_string(CoverKind kind);
// "additive", "input" or "output"; throws InvalidArgument naming the text otherwise.
CoverKind parse_cover_kind(std::string_view text);

// A pole of a member or the nominal with damping ratio below this is resonant: the default grid
// gets the points Im λ + k·|Re λ|, k = −2…2 (its half-power band), where the error peaks.
inline constexpr double kCoverResonantDamping = 0.05;

struct UcoverOptions {
  CoverKind kind = CoverKind::additive;
  int order = 2;  // of W (SB10YD), ≥ 0; the order returned may be lower (SB10YD cancels)
  // rad/s, ≥ 0, ascending, at least max(2, order + 1) points. Empty: musyn_frequencies of all the
  // plants (`points` from a decade below their slowest flexible mode to a decade above their
  // fastest pole) with every resonant pole's half-power band added (kCoverResonantDamping).
  Vector frequencies;
  Eigen::Index points = 200;
};

struct UncertaintyCover {
  CoverKind kind = CoverKind::additive;
  StateSpace W;      // SISO, stable, minimum phase; W·I on the channels of Δ
  Vector frequency;  // rad/s: the grid of the envelope and the fit
  Vector envelope;   // max over the members of σ̄ of the kind's error at each frequency
  Vector weight;     // |W(jω)| at each frequency
  // min over the grid of |W| / envelope (≥ 1 up to rounding: W is scaled to touch the envelope
  // there); the member (0-based) and frequency (rad/s) where it touches.
  double min_ratio = 0.0;
  Eigen::Index worst_member = 0;
  double worst_frequency = 0.0;
};

// σ̄ of each member's error (CoverKind) about the nominal at each frequency: members × frequencies.
// Throws InvalidArgument when a plant is discrete, a member's input or output count differs from
// the nominal's (naming the member), the frequencies are not ≥ 0, finite and ascending, or, for a
// multiplicative kind, the nominal is not invertible from that side (more inputs than outputs for
// `input`, more outputs than inputs for `output`, or σ_min(G₀(jω)) ≤ 1e-10·σ̄(G₀(jω)) at a
// frequency, naming it); as freqresp at a pole on the axis.
Matrix cover_errors(const StateSpace& nominal, const std::vector<StateSpace>& members,
                    CoverKind kind, const Vector& frequencies);

// The cover of the members about the nominal: the envelope of cover_errors, W fitted to it and
// scaled by max(envelope / |W|) so that |W(jω)| ≥ envelope at every frequency of the grid.
// Between grid points the envelope is not bounded: on a lightly damped plant it is a spike at each
// resonance, which the default grid samples across its half-power band (docs/robust.md measures
// the cover on a grid ten times denser). An envelope below 1e-12 of its peak (a member equal to
// the nominal there) is fitted as that floor. Throws InvalidArgument for no members, order < 0,
// too few frequencies, points < 2, or as cover_errors; NumericalError when SB10YD fails.
UncertaintyCover ucover(const StateSpace& nominal, const std::vector<StateSpace>& members,
                        const UcoverOptions& options = {});

// The cover as the M–Δ plant: inputs [w; u], outputs [z; y] (u, y the nominal's), w = Δ z with Δ
// one full complex block (`blocks`, for robstab(lft(P, K), blocks), or musyn's structure with a
// performance block after it), so that Fu(P, Δ) = G₀ + W Δ, G₀ (I + W Δ) or (I + W Δ) G₀:
//   additive  z = W u,     y = G₀ u + w     (Δ ny×nu)
//   input     z = W u,     y = G₀ (u + w)   (Δ nu×nu)
//   output    z = W G₀ u,  y = G₀ u + w     (Δ ny×ny)
// The states are G₀'s then W's copies. Throws InvalidArgument when the nominal is discrete.
struct CoverPlant {
  StateSpace P;
  BlockStructure blocks;
};
CoverPlant cover_plant(const StateSpace& nominal, const UncertaintyCover& cover);

}  // namespace quell
