// The thesis 5-DOF arm under H∞ mixed-sensitivity control (thesis section 4.5, Figs. 4.12–4.16):
// inputs [d (vertical force on the free base, dof1), m2, m3 (joint-2 and joint-3 moments, dof6
// and dof7)], the end effector's vertical displacement dof3.
//
// What the data allow (examples/five_dof/README.md): mode 1 (ω = 0) is the free-base
// translation, 0.11 at every vertical DOF and exactly 0 at the joints, so the joint moments
// cannot reach it, and a zero-mean random force on the base moves the whole arm: the absolute
// tip has a double pole at s = 0 that no joint controller can move (‖d → tip‖∞ = ∞ for every
// controller). The physically meaningful output is the tip relative to the base, dof3 − dof1:
// mode 1 drops out of it exactly (0.11 − 0.11), so the model without mode 1 (58 states) is the
// same map from [d, m2, m3] to the relative tip; the design is on its 10-state BMDC model (thesis:
// "BMDC with 5 modes") and verified on the 58 states.
//
// Generalized plant as test_two_link_hinf.cpp: d scaled by 2 kN, sensor noise through Wn,
// z = [Ws y; Wu m2; Wu m3]. A second design on the full 58-state plant (every mode in the model)
// reaches the thesis's ±0.4 mm and −128 dB with ~7·10⁴ N·m.
// Oracles: the exact zeros of the data (mode 1), closed-loop poles of the full-order relative
// plant, lsim under the thesis's kind of disturbance (seeded uniform [−2, 2] kN held at 100 Hz),
// the thesis's claims and the Octave baseline of the issue (−89 dB, 192 → 24.5 mm, ~230 N·m).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "quell/control/augw.hpp"
#include "quell/control/controller_reduction.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/loop_analysis.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/control/noisy_plant.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/reduction/modred.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/spec_lists.hpp"
#include "quell_test/thesis_disturbance.hpp"

namespace quell {
namespace five_dof_hinf_test {
namespace {

constexpr double kZeta = 5e-5;           // thesis section 3.8
constexpr double kForce = 2000.0;        // N, the disturbance range [−2, 2] kN (Fig. 4.12c)
constexpr double kHold = 0.01;           // s, 100 Hz as Appendix F
constexpr double kStep = 5e-4;           // s, the thesis's time step (section 4.5)
constexpr double kDuration = 2.0;        // s
constexpr Eigen::Index kBmdcOrder = 10;  // thesis: BMDC with 5 modes

const LoopSignals kSignals{
    .disturbances = {0}, .controls = {1, 2}, .measured = {0}, .performance = {0}};

// [d, m2, m3] → [tip (dof3), base (dof1)], absolute, 60 states.
StateSpace absolute_plant() {
  const ModalModel modes = read_modal_table(testing::example("five_dof/fivedof_modes.csv"));
  return modal_state_space(modes, testing::inputs({"d=dof1:disturbance", "m2=dof6", "m3=dof7"}),
                           testing::outputs({"tip=dof3", "base=dof1"}),
                           ModalDamping::uniform(kZeta))
      .sys;
}

// The tip relative to the base, dof3 − dof1, with mode 1 (states q1, q1_dot) removed.
StateSpace relative_plant(const StateSpace& absolute) {
  Matrix difference(1, 2);
  difference << 1.0, -1.0;
  const StateSpace relative = series(absolute, StateSpace::gain(difference));
  return modred(relative, {0, 1}, ModredMethod::truncate)
      .with_output_names({"tip_rel"})
      .with_input_groups(absolute.input_groups());
}

StateSpace bmdc(const StateSpace& full) {
  ReductionOptions options{.method = ReductionMethod::match_dc, .order = kBmdcOrder};
  options.compute_hinf_error = false;
  return reduce(full, options).sys;
}

// G with d scaled by kForce (w = 1 is the thesis's largest force): inputs [d̃, m2, m3].
StateSpace scaled_plant(const StateSpace& G) {
  Matrix scale = Matrix::Identity(3, 3);
  scale(0, 0) = kForce;
  return series(StateSpace::gain(scale), G);
}

// G [d, m2, m3 → tip_rel] with d scaled by kForce (w = 1 is the thesis's largest force) and the
// sensor noise n through Wn (quell::noisy_plant): inputs [d̃, m2, m3, n].
StateSpace design_plant(const StateSpace& G, const StateSpace& Wn) {
  return noisy_plant(
      G, {.disturbances = {0}, .controls = {1, 2}, .measured = {0}, .disturbance_scale = kForce},
      Wn);
}

struct Weights {
  StateSpace Ws, Wu, Wn;
};

// docs/hinf-designs.md: Ws = 2·10⁴/m flat (0.05 mm of relative tip per 2 kN); Wu high-pass of
// order 2, 0.01/N·m at DC (100 N·m per unit) to 1000/N·m above ~70 rad/s (the roll-off); Wn
// 10 µm of sensor noise rising to 1 m above ~150 rad/s. (Crossovers at 100 and 200 rad/s give
// −89 dB but leave the full loop unstable at 299 rad/s, Re +0.005.)
Weights roll_off_weights() {
  return {.Ws = weight_gain(2e4),
          .Wu = makeweight_geometric_mean(0.01, 70.0, 1000.0, 2),
          .Wn = makeweight_geometric_mean(1e-5, 150.0, 1.0)};
}

// Without enough roll-off (Wu reaches only 100/N·m, from 200 rad/s): a mode the 10-state model
// does not resolve (138 rad/s in the full loop) is destabilized.
Weights naive_weights() {
  return {.Ws = makeweight_geometric_mean(2e4, 30.0, 2.0),
          .Wu = makeweight_geometric_mean(0.01, 200.0, 100.0, 2),
          .Wn = makeweight_geometric_mean(1e-5, 300.0, 1.0)};
}

HinfResult design(const StateSpace& G, const Weights& w) {
  const StateSpace P =
      augw(design_plant(G, w.Wn), w.Ws, diagonal_weight({w.Wu, w.Wu}), std::nullopt);
  return hinfsyn(P, /*nmeas=*/1, /*ncon=*/2);
}

using testing::Disturbance;

Disturbance disturbance() {
  return testing::held_uniform_disturbance(kForce, kHold, kStep, kDuration);
}

void print(const char* name, const LoopCase& c) { testing::print_loop(name, c, "moments"); }

// Oracle: the data (Table J.3) themselves. Mode 1's joint entries are exactly 0 (not reachable
// from m2, m3) and its relative-tip entry is exactly 0 (0.11 − 0.11); its base-force entry is
// not, so the base force drives the absolute tip through a double integrator that every joint
// controller leaves in place (the absolute loop is not stable, its H∞ norm is infinite).
// Measured, open loop over 2 s: the base drifts 692 mm, the absolute tip 267 mm.
TEST(FiveDofHinf, BaseTranslationIsUnreachableFromTheJoints) {
  const StateSpace absolute = absolute_plant();
  EXPECT_EQ(absolute.B()(1, 1), 0.0);  // q1_dot row, m2
  EXPECT_EQ(absolute.B()(1, 2), 0.0);  // m3
  EXPECT_NE(absolute.B()(1, 0), 0.0);  // the base force
  EXPECT_NE(absolute.C()(0, 0), 0.0);  // the absolute tip sees q1
  Matrix difference(1, 2);
  difference << 1.0, -1.0;
  const StateSpace relative = series(absolute, StateSpace::gain(difference));
  EXPECT_EQ(relative.C()(0, 0), 0.0);
  EXPECT_EQ(relative.C()(0, 1), 0.0);
  // No controller of the joints moves mode 1: the absolute loop keeps the double pole at 0
  // and an infinite H∞ norm from the base force to the absolute tip.
  const LoopSignals absolute_signals{
      .disturbances = {0}, .controls = {1, 2}, .measured = {0}, .performance = {0, 1}};
  const HinfResult h = design(bmdc(relative_plant(absolute)), roll_off_weights());
  const StateSpace K = h.K.with_input_names({"tip"});
  const LoopAnalysis a = analyze_loop(absolute, K, absolute_signals);
  EXPECT_FALSE(a.stable);
  EXPECT_EQ(a.hinf_db[0], std::numeric_limits<double>::infinity());
  const auto [t, d] = disturbance();
  const LoopResponse open = simulate_loop(open_disturbance_loop(absolute, absolute_signals), d, t);
  std::cout << "open loop, 2 s: absolute tip " << open.peak(0) * 1e3 << " mm, base "
            << open.peak(1) * 1e3 << " mm\n";
}

// Spillover: a design on the 10-state model without enough roll-off destabilizes the 58-state
// plant (oracle: its closed-loop poles). Measured: reduced loop stable, full loop pole
// +0.036 ± 138j.
TEST(FiveDofHinf, NaiveReducedDesignDestabilizesTheFullPlant) {
  const StateSpace full = relative_plant(absolute_plant());
  const StateSpace reduced = bmdc(full);
  const HinfResult h = design(reduced, naive_weights());
  EXPECT_TRUE(analyze_loop(reduced, h.K, kSignals).stable);
  const LoopAnalysis on_full = analyze_loop(full, h.K, kSignals);
  EXPECT_FALSE(on_full.stable);
  std::cout << "naive: full-order worst pole " << on_full.worst_pole << "\n";
}

// The roll-off design on the 10-state BMDC model, verified on the 58-state relative plant
// (oracle: closed-loop poles; lsim of the same loop). Measured (2 s, seed 2026): γ 2.0·10⁴, a
// 15-state controller; full loop stable (worst pole −0.0061 ± 299j: the spillover halves that
// mode's open-loop damping 0.015), relative tip H∞ −86.7 dB (the Octave baseline:
// −89 dB), peak 716 mm open loop → 58.9 mm, joint moments within 2294 and 204 N·m. The
// thesis's −128 dB and ±0.4 mm are not reached: a 10× larger Ws gives −94 dB on the reduced
// model and destabilizes the full one (docs/hinf-designs.md).
TEST(FiveDofHinf, RollOffDesignOnBmdcStabilizesTheFullPlant) {
  const StateSpace full = relative_plant(absolute_plant());
  ASSERT_EQ(full.nx(), 58);
  const StateSpace reduced = bmdc(full);
  const HinfResult h = design(reduced, roll_off_weights());
  const auto [t, d] = disturbance();
  const LoopComparison c = compare_loops(full, reduced, h.K, kSignals, d, t);
  std::cout << "roll-off design: gamma " << h.gamma << ", controller " << h.K.nx() << " states\n";
  print("FOL", c.full_open);
  print("FCL", c.full_closed);
  print("ROL", c.reduced_open);
  print("RCL", c.reduced_closed);
  EXPECT_TRUE(c.reduced_closed.analysis.stable);
  EXPECT_TRUE(c.full_closed.analysis.stable);
  EXPECT_LT(c.full_closed.response.peak(0), 0.2 * c.full_open.response.peak(0));
  EXPECT_LT(c.full_closed.response.peak(0), 0.06);                    // m
  EXPECT_LT(c.full_closed.response.peak.tail(2).maxCoeff(), 2400.0);  // N·m
  EXPECT_LT(c.full_closed.analysis.hinf_db[0], -86.0);
}

// ---- Design on the full 58-state relative plant ----------------------------------------------
// Every mode is in the design model, so there is no spillover to avoid and the controller may
// act across the arm's modes. Tip measured only, as in the thesis.

constexpr double kThesisTipHinfDb = -128.0;  // thesis Fig. 4.15
constexpr double kTipTarget = 1e-3;          // m, the target (thesis: ±0.4 mm)

// Generalized plant (augw, disturbance form, its sensor-noise option):
// y = G [2 kN·d̃; m2; m3] + 10⁻⁵ n, z = [Ws y_noise-free; Wu m2; Wu m3]. Ws = 2·10⁶/m flat
// (0.5 µm of relative tip per 2 kN); Wu order 2 from 10⁻⁴/N·m at DC (10⁴ N·m per unit) to
// 1000/N·m above ~400 rad/s. z weighs the noise-free tip, so the noise sets no floor on γ.
HinfResult full_plant_design(const StateSpace& full) {
  const StateSpace G =
      scaled_plant(full).with_input_groups({{"control", {1, 2}}, {"disturbance", {0}}});
  const StateSpace Wu = makeweight_geometric_mean(1e-4, 400.0, 1000.0, 2);
  const StateSpace P =
      augw(G, weight_gain(2e6), diagonal_weight({Wu, Wu}), std::nullopt, {.sensor_noise = 1e-5});
  return hinfsyn(P, /*nmeas=*/1, /*ncon=*/2);
}

// The thesis's claims on the meaningful output, reached by a design on the full relative plant
// (oracles: the full loop's poles; lsim under the thesis's disturbance against the issue's
// < 1 mm; the thesis's −128 dB). Measured (2 s, seed 2026): γ 752, a 62-state controller (58
// plant + 4 weight states); full loop stable (worst pole −0.0026 ± 52.2j: mode 3, whose joint and
// tip rows are 0.01, keeps about its open-loop damping); relative tip 716 mm open loop →
// ±0.415 mm (thesis ±0.4 mm), H∞ −134.6 dB (thesis −128 dB), joint moments within 6.94·10⁴
// (joint 2) and 2.01·10⁴ N·m (joint 3) (thesis ~5·10⁵ N·m). The controller hardly reduces: 10 of
// its states are unstable (kept), and matched DC to 60 states keeps the loop stable at −134.4 dB
// (bound 66) while 50 do not (bound 2·10⁶; matched DC used to throw here, rcond 4e-15 of the
// unbalanced Schur-decoupled A).
TEST(FiveDofHinf, FullPlantDesignReachesTheThesisTarget) {
  const StateSpace full = relative_plant(absolute_plant());
  const HinfResult h = full_plant_design(full);
  const auto [t, d] = disturbance();
  const LoopAnalysis a = analyze_loop(full, h.K, kSignals);
  ASSERT_TRUE(a.stable);
  const LoopCase fc{a, simulate_loop(a.disturbance_loop, d, t)};
  std::cout << "full-plant design: gamma " << h.gamma << ", controller " << h.K.nx()
            << " states; tip H-inf " << a.hinf_db[0] << " dB (thesis " << kThesisTipHinfDb
            << " dB)\n";
  print("FCL", fc);
  EXPECT_LT(fc.response.peak(0), kTipTarget);
  EXPECT_LT(a.hinf_db[0], kThesisTipHinfDb);
  const auto reduced = [&](Eigen::Index order) {
    return analyze_loop(
        full, reduce_controller(h.K, {.method = ModredMethod::match_dc, .order = order}).controller,
        kSignals);
  };
  const LoopAnalysis sixty = reduced(60);
  EXPECT_TRUE(sixty.stable);
  EXPECT_LT(sixty.hinf_db[0], kThesisTipHinfDb);
  EXPECT_FALSE(reduced(50).stable);
}

}  // namespace
}  // namespace five_dof_hinf_test
}  // namespace quell
