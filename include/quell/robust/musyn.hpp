// μ-synthesis by D–K iteration (MATLAB musyn; Doyle, "Structured uncertainty in control system
// design", CDC 1985; Skogestad & Postlethwaite, "Multivariable Feedback Control", 2nd ed., 2005,
// §8.12; Zhou, Doyle & Glover, "Robust and Optimal Control", 1996, ch. 11): alternate the K step,
// hinfsyn on the plant scaled by D(s) on its uncertainty channels, and the D step, the scalings
// of μ's upper bound of the closed loop at each frequency fitted by stable minimum-phase rational
// functions (SLICOT SB10YD), while the peak of μ falls.
//
//   const MusynResult r = musyn(P, parse_block_structure("-1,0;-1,0;2,2"), /*nmeas=*/1,
//                               /*ncon=*/1);
//   r.K        // u = K y (hinfsyn's sign), the iteration of least peak μ
//   r.history  // γ and peak μ of each iteration
#pragma once

#include <string>
#include <vector>

#include "quell/control/hinfsyn.hpp"
#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/block_structure.hpp"

namespace quell {

struct MusynOptions {
  HinfOptions hinf;  // the K step, on every iteration
  // The frequencies of μ and of the D fits (rad/s, ≥ 0, ascending, at least order + 1); empty:
  // musyn_frequencies(P, 100).
  Vector frequencies;
  int order = 2;            // of each fitted scale d(s) (SB10YD), ≥ 0
  int max_iterations = 10;  // K steps in all, ≥ 1
  // The iteration goes on while the peak of μ falls below (1 − tolerance) times the best so far.
  double tolerance = 1e-2;
};

struct MusynIteration {
  double gamma = 0.0;    // hinfsyn's γ on the D-scaled plant (iteration 0: D = I)
  double peak_mu = 0.0;  // max over the grid of μ's upper bound of Fl(P, K), the whole structure
  double peak_frequency = 0.0;  // rad/s where it peaks
  Eigen::Index controller_states = 0;
};

enum class MusynStop {
  no_scales,       // one block with a scalar D: D–K is hinfsyn (D cancels)
  stalled,         // the last iteration's peak μ did not fall by the tolerance
  max_iterations,  // options.max_iterations K steps done
  failed,          // a later K or D step failed (stop_message says why); the best is returned
};

struct MusynResult {
  StateSpace K;          // u = K y from the last nmeas outputs to the last ncon inputs of P
  double gamma = 0.0;    // history[best].gamma
  double peak_mu = 0.0;  // history[best].peak_mu ≤ history[0].peak_mu
  std::size_t best = 0;  // the iteration K comes from: the least peak μ
  std::vector<MusynIteration> history;  // every iteration, in order
  MusynStop stop = MusynStop::no_scales;
  std::string stop_message;  // the error of a failed step (empty otherwise)
  // μ's upper bound of the returned loop at each frequency of the grid.
  Vector frequency, mu_upper;
};

// D–K iteration on the generalized plant P (continuous) with inputs [w; d; u] and outputs
// [z; e; y] (the last ncon inputs are the controls u, the last nmeas outputs the measurements y)
// and the structure of Δ: diag(Δ, Δp) closes [w; d] = Δ [z; e], so P has Σr + ncon inputs and
// Σc + nmeas outputs for blocks of Σr rows and Σc columns (a robust-performance design puts a full
// complex block for d ← e last, as MATLAB musyn does). Iteration 0 is hinfsyn(P); each further
// one scales P by D(s) = diag(dᵢ(s) I) on z and D(s)⁻¹ on w, dᵢ fitted (stable, minimum phase,
// of the chosen order) to the magnitudes of the D scales of μ's upper bound of the last loop at
// each frequency, the real blocks taken as complex for the scales (the D–K step of Doyle 1985;
// μ itself keeps them real). A repeated scalar's scale is the diagonal of its D, the last block's
// last scale is 1 (D is unique up to a factor). The controller returned is the iteration of least
// peak μ, never worse than iteration 0's. Throws InvalidArgument when P is discrete, the
// structure does not fit P, nmeas, ncon or the options are out of range (naming them); as
// hinfsyn for iteration 0. A later step that fails stops the iteration (MusynStop::failed).
MusynResult musyn(const StateSpace& P, const BlockStructure& blocks, Eigen::Index nmeas,
                  Eigen::Index ncon, const MusynOptions& options = {});

const char* to_string(MusynStop stop);

// musyn's default grid: `points` (≥ 2) log-spaced frequencies from a decade below the slowest
// flexible mode of P (the slowest pole above 1e-6 of the fastest: rigid modes left out) to a
// decade above its fastest pole (a plant mode or a weight's pole); default_frequencies(P) when P
// has no nonzero pole. Throws InvalidArgument for a discrete P or fewer than 2 points.
Vector musyn_frequencies(const StateSpace& P, Eigen::Index points = 100);

}  // namespace quell
