// Worst-case gain of a loop channel over uncertain real parameters (MATLAB wcgain): the peak over
// frequency of the largest σ̄ of the channel over the parameter box, bounded below by actual
// parameter values (a local search over the box, each candidate's closed loop evaluated by its
// H∞ norm) and above by the skewed μ of the loop with a fictitious full complex performance block
// (Zhou, Doyle & Glover, "Robust and Optimal Control", 1996, Theorem 11.9, the main loop
// theorem: μ_{diag(Δ, Δp)}(diag(I, I/β)·N(jω)) < 1 iff the loop is stable and
// σ̄(Fu(N(jω), Δ)) < β for every Δ in the box; Packard & Doyle, Automatica 29, 1993, §10), β
// found by a bracketing search at each frequency.
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/mussv.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell {

struct WcgainOptions {
  // The skewed μ's lower bound at the upper bound's peak, whose perturbation is one start of the
  // search for the worst parameters (the search on β uses the upper bound alone).
  MussvOptions mussv;
  // The frequencies of the upper bound and the Bode data (rad/s, ≥ 0, ascending); empty: ω = 0
  // and the default grid of the nominal loop (100 points).
  Vector frequencies;
  // The search on β at each frequency stops when its bracket is narrower than this
  // (relative); the upper bound is the bracket's upper end, certified by μ's upper bound ≤ 1.
  double gain_tolerance = 1e-4;
  // The local maxima of the upper bound on the grid that are refined by golden-section search
  // between their grid neighbours (largest first), to a bracket of 1e-4·ω.
  int peaks = 3;
};

struct WorstCaseGain {
  // lower ≤ sup over the box of ‖T(p)‖∞ ≤ upper (upper on the grid and its refinements, as
  // MATLAB's). lower is ‖T‖∞ of the loop built from the plant at `worst` (instantiate, then
  // closed with K), upper = inf when μ's upper bound does not certify stability over the box;
  // lower = inf when a plant in the box (the one at `worst`) gives an unstable loop.
  double lower = 0.0, upper = 0.0;
  double lower_frequency = 0.0;  // rad/s where the loop at `worst` peaks
  double upper_frequency = 0.0;  // rad/s where the upper bound peaks
  // The values (value_names): the parameters in physical units, then the delays (s), the worst
  // a coordinate search over [0, max_delay] finds at the worst parameters (a grid and the delay
  // equivalent to the skewed-μ perturbation at the upper bound's peak); its complex blocks enter
  // the upper bound as every other block.
  std::vector<double> worst;
  double nominal = 0.0;  // ‖T‖∞ at the parameters' nominal values
  double nominal_frequency = 0.0;
  // The Bode data on the grid (ascending, the refinement points included): σ̄ of the channel of
  // the nominal loop, of the worst loop, and the upper bound at each frequency.
  Vector frequency, nominal_sigma, worst_sigma, upper_sigma;
  double gap() const;  // upper / lower (inf if lower = 0, 1 if both are inf)
};

// The worst-case gain of the channel d → e of the loop of `plant` under the controller K. The
// plant's inputs after Δ's are [d; u] and its outputs after Δ's [e; y]; K maps y (the last
// K.nu() outputs) to u (the last K.ny() inputs) with u = −K y, the channel is what is left: the
// first nu − K.ny() inputs to the first ny − K.nu() outputs. Throws InvalidArgument if K leaves no
// input or no output for the channel, has more inputs or outputs than the plant, the loop at the
// ranges' centres is unstable, the frequencies are not ≥ 0 and ascending, or the options are out
// of range (gain_tolerance not in (0, 1), peaks < 0); NumericalError where the loop has a pole
// on the axis at a grid frequency or mussv fails.
WorstCaseGain wcgain(const UncertainModel& plant, const StateSpace& K,
                     const WcgainOptions& options = {});

}  // namespace quell
