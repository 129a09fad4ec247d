// The three Must-show controllers of issue 8, built as the control tests build them
// (tests/control/test_cantilever_lqr.cpp, test_two_link_hinf.cpp, test_five_dof_hinf.cpp and
// docs/hinf-designs.md): each with its full-order plant, the loop's signals, the sample time of
// its real-time loop and the thesis's kind of disturbance on that grid.
#pragma once

#include <string>

#include "quell/control/loop_analysis.hpp"

namespace quell::testing {

struct ThesisDesign {
  std::string name;
  StateSpace plant;       // continuous, full order
  LoopSignals signals;    // disturbance → tip; controls; measured tip
  StateSpace controller;  // continuous (reduced where the full loop stays stable)
  double Ts = 0.0;        // s
  Matrix d;               // samples × 1 on t_k = k·Ts, seed 2026
};

// The cantilever (ζ = 0.02, 40 states) with the LQG controller on its 4-state BMDC model; the
// disturbance moment at the control point (rot_L6), uniform ±10 N·m held 0.5 ms.
ThesisDesign cantilever_lqg();
// The 2L2JM (40 states) with the roll-off H∞ controller of the 8-state BMDC model (13 states:
// not reducible without losing the full loop, test_two_link_hinf.cpp), ±10 N held 10 ms.
ThesisDesign two_link_hinf();
// The 5-DOF arm, relative tip (58 states), the roll-off H∞ controller of the 10-state BMDC
// model reduced by reduce_controller; ±2 kN on the base held 10 ms.
// reduced = false: the full-order controller (15 states: 10 plant + 5 weight),
// "five_dof_hinf_full".
ThesisDesign five_dof_hinf(bool reduced = true);
// The 5-DOF design on the full 58-state relative plant (test_five_dof_hinf.cpp
// FullPlantDesignReachesTheThesisTarget, docs/hinf-designs.md): Ws = 2·10⁶ /m, Wu order 2 from
// 10⁻⁴ to 1000 /(N·m) about 400 rad/s, sensor noise 10⁻⁵ m; a 62-state controller.
ThesisDesign five_dof_full_plant_hinf();

}  // namespace quell::testing
