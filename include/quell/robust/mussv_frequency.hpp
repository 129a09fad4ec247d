// μ of a linear system M(s) over frequency (MATLAB mussv on a frequency response): the bounds of
// quell::mussv at each frequency of a grid, refined by golden-section search around the largest
// local maxima of the upper bound (Packard & Doyle, Automatica 29, 1993, §10: robust stability
// of the loop M–Δ holds for all stable Δ in the structure with ‖Δ‖∞ < 1/β iff μ(M(jω)) ≤ β for
// every ω).
#pragma once

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/block_structure.hpp"
#include "quell/robust/mussv.hpp"

namespace quell {

struct MussvFrequencyOptions {
  MussvOptions mussv;  // at each frequency
  // The local maxima of the upper bound on the grid that are refined (largest first), each by a
  // golden-section search between its grid neighbours to a bracket of peak_tolerance·ω.
  int peaks = 3;
  double peak_tolerance = 1e-4;
  // false: the lower bound only where the upper bound exceeds the best lower bound found (the
  // peak bounds are the same; elsewhere lower is 0); true: the lower bound at every frequency.
  bool lower_everywhere = false;
};

struct MussvFrequencyResult {
  Vector frequency;     // rad/s, ascending: the grid and the points of the refinement
  Vector upper, lower;  // the bounds at each frequency (lower: see lower_everywhere)
  double peak_upper = 0.0, peak_upper_frequency = 0.0;  // max of upper and where
  double peak_lower = 0.0, peak_lower_frequency = 0.0;  // max of lower and where
  // mussv at peak_lower_frequency: its Delta (σ̄ = 1/peak_lower) makes I − M(jω)Δ singular.
  MussvResult worst;
  // peak_upper / peak_lower: the gap of the bounds on the peak of μ (inf if peak_lower = 0).
  double gap() const;
};

// μ bounds of M(jω) (discrete: M(e^{jωTs})) for the structure (M has Σc outputs and Σr inputs
// for blocks of Σr rows and Σc columns) at the frequencies w (rad/s, ≥ 0, finite, ascending,
// at least one) plus the refinement points. A modal (block-diagonal) M costs O(n) per frequency
// (quell::freqresp's residue form). Throws InvalidArgument if M does not fit the structure or
// w is empty, not ascending, negative or not finite; NumericalError where M has a pole on the
// axis or mussv fails.
MussvFrequencyResult mussv_frequency(const StateSpace& M, const BlockStructure& blocks,
                                     const Vector& w, const MussvFrequencyOptions& options = {});

}  // namespace quell
