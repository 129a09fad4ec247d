// Portable C99 for a gain-scheduled controller (docs/codegen.md "A scheduled controller"): the
// tables of the point controllers of a DiscreteSchedule (quell/schedule/discrete_schedule.hpp)
// as `static const float` arrays (Ã = A − I, B, C, D per grid point, printed exactly as
// c99_emitter.hpp does) and the grid's values, and one step that interpolates them multilinearly
// at the scheduling variables given at run time (Numerical Recipes 3rd ed. §3.6), each clamped
// to its grid [first, last]:
//   w_c = Πₖ (1 − tₖ or tₖ) over the ≤ 2^v corners c of the cell of θ,
//   u = Σ_c w_c (C_c x + D_c y),  d = Σ_c w_c (Ã_c x + B_c y),  x ← x + d
// — the interpolated matrices applied without forming them (the same sum, Σ_c w_c = 1). The
// scheduling variables are the last PREFIX_NV entries of y (PREFIX_NY = PREFIX_NM + PREFIX_NV),
// so the step has the signature of emit_c99's and the host-in-the-loop and processor-in-the-loop
// tools run it unchanged. A non-finite entry of y resets the state, sets u = 0 and counts a
// fault; no saturation (the schedule's designs are unconstrained).
//
//   const GeneratedCode code = emit_scheduled_c99(discretize_schedule(c, 1e-3), {.prefix = "k"});
#pragma once

#include "quell/codegen/c99_emitter.hpp"
#include "quell/schedule/discrete_schedule.hpp"

namespace quell::codegen {

// code.measurements is p + v, code.multiply_adds the worst step's (2^v corners, each a dense
// step and the weighting). Throws InvalidArgument as emit_c99 (prefix, a coefficient that
// overflows float32), for a saturation or float64 precision (not supported here), and as
// check_discrete_schedule.
GeneratedCode emit_scheduled_c99(const DiscreteSchedule& schedule, const C99Options& options);

}  // namespace quell::codegen
