// The thesis 2L2JM under H∞ mixed-sensitivity control (thesis section 4.4, Figs. 4.7–4.11):
// inputs [τ1 (joint-1 torque), d (force on link 1 at L/6), τ2 (joint-2 torque)], the tip
// displacement measured; the controller designed on the 8-state BMDC model (thesis: "BMDC with
// 4 modes") and closed around the full 40-state plant (docs/hinf-designs.md).
//
// Generalized plant (quell::augw, disturbance form) on G = BMDC with the disturbance scaled by
// 10 N (w = 1 is the thesis's largest force) and a sensor-noise input n through Wn:
//   y = G [τ1; 10·d̃; τ2] + Wn n,   z = [Ws y; Wu τ1; Wu τ2],   u = K y.
// Ws (performance) and Wu (effort) as below; Wn·Wu is the robustness weight for the neglected
// modes: the map n → Wu u is Wn·Wu·K·S, so γ bounds ‖K S‖ by γ/|Wn Wu|, and by the small-gain
// theorem the full plant G + Δ stays stable where |Wn Wu| > γ|Δ| (Δ = the BMDC error, 0.23 m/N·m
// at mode 5, 624 rad/s, 0.43 at mode 6, 839 rad/s).
//
// The design that meets the thesis's target (tip within ±4 mm, torques within ±2 N·m) also
// measures the two joint angles (the steppers' step counts) and is designed on a 16-state BMDC
// model that keeps modes 1–8 (up to 1676 rad/s): see "Joint angles measured" below.
//
// Oracles: closed-loop poles of the FULL plant (stability, a second model), lsim under the
// thesis's kind of disturbance (seeded uniform [−10, 10] N held at 100 Hz, Appendix F), the
// thesis's targets and numbers (tip within ±4 mm, torques within ±2 Nm, −58.2 dB), the spillover
// the issue reports for a naive design (unstable full-order loop).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "quell/control/augw.hpp"
#include "quell/control/controller_reduction.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/loop_analysis.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/control/noisy_plant.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/spec_lists.hpp"
#include "quell_test/thesis_disturbance.hpp"

namespace quell {
namespace two_link_hinf_test {
namespace {

constexpr double kZeta = 5e-5;          // thesis section 3.8
constexpr double kForce = 10.0;         // N, the disturbance range [−10, 10] (Fig. 4.7c)
constexpr double kHold = 0.01;          // s, 100 Hz as Appendix F
constexpr double kStep = 5e-4;          // s, the thesis's time step (section 4.4)
constexpr double kDuration = 2.0;       // s
constexpr Eigen::Index kBmdcOrder = 8;  // thesis: BMDC with 4 modes

const LoopSignals kSignals{
    .disturbances = {1}, .controls = {0, 2}, .measured = {0}, .performance = {0}};

// [τ1, d, τ2] → the given outputs of the 40-state modal model.
StateSpace plant(const std::vector<std::string>& outputs) {
  const ModalModel modes = read_modal_table(testing::example("two_link/twolink_modes.csv"));
  return modal_state_space(
             modes, testing::inputs({"tau1=hinge_rot", "d=L6_disp:disturbance", "tau2=middle_rot"}),
             testing::outputs(outputs), ModalDamping::uniform(kZeta))
      .sys;
}

StateSpace full_plant() { return plant({"tip=tip_disp"}); }

StateSpace bmdc(const StateSpace& full, Eigen::Index order = kBmdcOrder) {
  ReductionOptions options{.method = ReductionMethod::match_dc, .order = order};
  options.compute_hinf_error = false;
  return reduce(full, options).sys;
}

// G [τ1, d, τ2 → tip] with d scaled by force_scale and the sensor noise n through Wn at the
// measurement (quell::noisy_plant): inputs [d̃, τ1, τ2, n].
StateSpace design_plant(const StateSpace& G, double force_scale, const StateSpace& Wn) {
  return noisy_plant(
      G,
      {.disturbances = {1}, .controls = {0, 2}, .measured = {0}, .disturbance_scale = force_scale},
      Wn);
}

struct Weights {
  double force_scale;  // N per unit of w
  StateSpace Ws, Wu, Wn;
};

// The design of docs/hinf-designs.md: Ws = 250/m (4 mm of tip per 10 N, flat: a low-pass Ws
// lets the barely detectable rigid combination at 1.24 rad/s set γ and leaves modes 3–4
// undamped), Wu high-pass of order 2 (0.05/N·m at DC, 500/N·m above ~300 rad/s: the roll-off),
// Wn high-pass (10 µm of sensor noise at DC rising to 1 m above ~400 rad/s): |Wn Wu| ≈ 500
// above mode 5 covers γ|Δ|.
Weights roll_off_weights() {
  return {.force_scale = kForce,
          .Ws = weight_gain(250.0),
          .Wu = makeweight_geometric_mean(0.05, 300.0, 500.0, 2),
          .Wn = makeweight_geometric_mean(1e-5, 400.0, 1.0)};
}

// A naive design: constant performance weight, first-order effort weight (MATLAB makeweight(0.5,
// 100, 100)), constant 10 µm sensor noise, unscaled disturbance: nothing covers the modes the
// 8-state model neglects.
Weights naive_weights() {
  return {.force_scale = 1.0,
          .Ws = weight_gain(250.0),
          .Wu = makeweight(0.5, 100.0, 100.0),
          .Wn = weight_gain(1e-5)};
}

HinfResult design(const StateSpace& G, const Weights& w) {
  const StateSpace P =
      augw(design_plant(G, w.force_scale, w.Wn), w.Ws, diagonal_weight({w.Wu, w.Wu}), std::nullopt);
  return hinfsyn(P, /*nmeas=*/1, /*ncon=*/2);
}

using testing::Disturbance;

Disturbance disturbance() {
  return testing::held_uniform_disturbance(kForce, kHold, kStep, kDuration);
}

void print(const char* name, const LoopCase& c) { testing::print_loop(name, c, "torques"); }

// The spillover of the issue (Octave baseline: full-order poles with Re +28 and +3.8): a design
// on the 8-state model without a margin for the neglected modes is stable on that model and
// unstable on the full one. Measured: reduced loop stable; full loop pole 17.3 ± 645 j (mode 5,
// 624 rad/s, pushed unstable).
TEST(TwoLinkHinf, NaiveReducedDesignDestabilizesTheFullPlant) {
  const StateSpace full = full_plant();
  const StateSpace reduced = bmdc(full);
  const HinfResult h = design(reduced, naive_weights());
  EXPECT_TRUE(analyze_loop(reduced, h.K, kSignals).stable);
  const LoopAnalysis on_full = analyze_loop(full, h.K, kSignals);
  EXPECT_FALSE(on_full.stable);
  EXPECT_GT(on_full.worst_pole_margin, 1.0);
  std::cout << "naive: full-order worst pole " << on_full.worst_pole << "\n";
}

// The roll-off design: the controller from the 8-state model stabilizes the FULL 40-state plant
// (oracle: its closed-loop poles), and the full loop's response under the thesis's disturbance
// is bounded (oracle: lsim of the same loop, finite and the same as the reduced loop's to a few
// percent since the neglected modes are barely excited). Measured (2 s, seed 2026): γ 250, a
// 13-state controller; tip within ±9.57 mm (open loop 130 mm, drifting on the rigid modes),
// torques within 1.62 and 1.51 N·m (the thesis's ±2 N·m); tip H∞ −54.7 dB on the BMDC model
// (thesis −58.2 dB) but −29.8 dB on the full plant, at mode 5 (624 rad/s), which the controller
// rolls off and leaves at its open-loop ζ = 5e-5. The thesis's ±4 mm is not reached.
TEST(TwoLinkHinf, RollOffDesignOnBmdcStabilizesTheFullPlant) {
  const StateSpace full = full_plant();
  const StateSpace reduced = bmdc(full);
  const HinfResult h = design(reduced, roll_off_weights());
  ASSERT_EQ(reduced.nx(), kBmdcOrder);
  const auto [t, d] = disturbance();
  const LoopComparison c = compare_loops(full, reduced, h.K, kSignals, d, t);
  std::cout << "roll-off design: gamma " << h.gamma << ", controller " << h.K.nx()
            << " states, shift " << h.shift_used << "\n";
  print("FOL", c.full_open);
  print("FCL", c.full_closed);
  print("ROL", c.reduced_open);
  print("RCL", c.reduced_closed);
  EXPECT_TRUE(c.reduced_closed.analysis.stable);
  EXPECT_TRUE(c.full_closed.analysis.stable);
  EXPECT_LT(c.full_closed.response.peak(0), c.full_open.response.peak(0));
  EXPECT_NEAR(c.full_closed.response.peak(0), c.reduced_closed.response.peak(0),
              0.05 * c.reduced_closed.response.peak(0));
  EXPECT_LT(c.full_closed.response.peak(0), 0.025);                // m
  EXPECT_LT(c.full_closed.response.peak.tail(2).maxCoeff(), 2.0);  // N·m, the thesis's range
  EXPECT_LT(c.full_closed.analysis.hinf_db[0], -14.0);
}

// Controller reduction and discretization for the real-time loop, each closed around the FULL
// plant (oracle: closed-loop poles). The 13-state controller (8 plant + 5 weight states) is
// hardly reducible: balanced truncation to 12 states (the next pair boundary below 13) has the
// bound 2.48 and the full loop is then unstable, which the check reports. Sampled at 20 kHz
// (tustin, plant zoh) the loop is stable with the tip's H∞ within 0.01 dB of the continuous loop
// (measured −29.8175 vs −29.8182 dB). At 5–10 kHz the closed-loop pole −8e-5 ± 1.24j (the rigid
// combination the tip hardly sees) maps to |z| = 1 − 1e-8, at the rounding level of the discrete
// eigenvalues (docs/hinf-designs.md).
TEST(TwoLinkHinf, ReducedControllerIsCheckedAndSampledLoopMatches) {
  const StateSpace full = full_plant();
  const HinfResult h = design(bmdc(full), roll_off_weights());
  ASSERT_EQ(h.K.nx(), 13);
  const double continuous = analyze_loop(full, h.K, kSignals).hinf_db[0];
  const ControllerReduction r =
      reduce_controller(h.K, {.method = ModredMethod::truncate, .order = 11});
  const LoopAnalysis reduced = analyze_loop(full, r.controller, kSignals);
  const DiscreteLoop sampled = discretize_loop(full, h.K, kSignals, 5e-5);
  std::cout << "controller " << h.K.nx() << " -> " << r.controller.nx() << " states (bound "
            << r.error_bound << "): full loop " << (reduced.stable ? "stable" : "UNSTABLE")
            << "; sampled at 20 kHz: " << (sampled.analysis.stable ? "stable" : "UNSTABLE")
            << ", tip " << sampled.analysis.hinf_db[0] << " dB (continuous " << continuous
            << " dB)\n";
  EXPECT_EQ(r.controller.nx(), 12);  // rounded up to a pair boundary
  EXPECT_GT(r.error_bound, 1.0);
  EXPECT_FALSE(reduced.stable);
  EXPECT_TRUE(sampled.analysis.stable);
  EXPECT_NEAR(sampled.analysis.hinf_db[0], continuous, 0.01);
}

// ---- Joint angles measured -------------------------------------------------------------------
// With the tip alone one combination of the two rigid modes is barely detectable (a closed-loop
// pole stays at −8e-5 ± 1.24j) and the controller must roll off before mode 5. The steppers'
// step counts give the joint angles θ1 (hinge_rot) and θ2 (middle_rot, the DOF τ2 acts on):
// collocated with the torques, they make the rigid modes observable and modes 5–8 dampable.

constexpr double kThesisTipHinfDb = -58.2;  // thesis Fig. 4.10, full closed loop
constexpr double kTipTarget = 4e-3;         // m, the thesis's ±4 mm (the target: 5 mm)
constexpr double kTorqueLimit = 2.0;        // N·m, the thesis's ±2 N·m
constexpr double kTipNoise = 1e-5;          // m, tip sensor noise weight (as the tip-only design)
constexpr double kJointNoise = 1e-4;        // rad, joint-angle noise weight
constexpr Eigen::Index kJointDesignOrder = 16;  // BMDC keeping modes 1–8 (≤ 1676 rad/s)

const LoopSignals kJointSignals{
    .disturbances = {1}, .controls = {0, 2}, .measured = {0, 1, 2}, .performance = {0}};

StateSpace full_plant_with_joints() {
  return plant({"tip=tip_disp", "theta1=hinge_rot", "theta2=middle_rot"});
}

// augw's sensor noise is one level for every measurement; the angles are scaled by
// kTipNoise / kJointNoise so that the common level kTipNoise is kJointNoise rad on them. The
// scaling is folded into the controller returned, so it takes [tip (m); θ1; θ2 (rad)].
Matrix measurement_scale() {
  Matrix scale = Matrix::Identity(3, 3);
  scale(1, 1) = scale(2, 2) = kTipNoise / kJointNoise;
  return scale;
}

struct JointDesign {
  HinfResult h;
  StateSpace K;  // [tip; θ1; θ2] → [τ1; τ2]
};

// Generalized plant (augw, disturbance form): y = S G [τ1; 10·d̃; τ2] + kTipNoise·n,
// z = [Ws tip; Wu τ1; Wu τ2]. Ws = 600/m, flat, on the noise-free tip only (1.7 mm of tip per
// 10 N; a MIMO 1×3 weight picks the tip); Wu as the tip-only design (0.05/N·m at DC rising to
// 500/N·m above ~300 rad/s, order 2: the roll-off for the modes above the design model).
// The tip's weight on the measurement vector [tip; θ1; θ2]: `tip` (1×1) on the first entry.
StateSpace tip_only(const StateSpace& tip) {
  Matrix pick = Matrix::Zero(1, 3);
  pick(0, 0) = 1.0;
  return series(StateSpace::gain(pick), tip);
}

JointDesign design_with_joints(const StateSpace& model,
                               const StateSpace& Ws = tip_only(weight_gain(600.0))) {
  Matrix force = Matrix::Identity(3, 3);
  force(1, 1) = kForce;
  const Matrix scale = measurement_scale();
  const StateSpace G = series(series(StateSpace::gain(force), model), StateSpace::gain(scale))
                           .with_input_groups({{"control", {0, 2}}, {"disturbance", {1}}});
  const StateSpace Wu = makeweight_geometric_mean(0.05, 300.0, 500.0, 2);
  const StateSpace P =
      augw(G, Ws, diagonal_weight({Wu, Wu}), std::nullopt, {.sensor_noise = kTipNoise});
  HinfResult h = hinfsyn(P, /*nmeas=*/3, /*ncon=*/2);
  StateSpace K = series(StateSpace::gain(scale), h.K);
  return {std::move(h), std::move(K)};
}

void expect_meets_target(const LoopCase& c) {
  EXPECT_TRUE(c.analysis.stable);
  EXPECT_LT(c.response.peak(0), kTipTarget);
  EXPECT_LT(c.response.peak.tail(2).maxCoeff(), kTorqueLimit);
}

// The design that meets the thesis's target, closed around the FULL 40-state plant (oracles: the
// full loop's poles; lsim under the thesis's disturbance against the thesis's ±4 mm and ±2 N·m;
// the reduced loop as a second model, whose time response must agree). Measured (2 s, seed
// 2026): γ 26.40, a 20-state controller (16 plant + 4 weight states); full loop stable (worst
// pole −0.108 ± 1676j, mode 8), tip within ±3.53 mm (open loop 130 mm), torques within 1.86 and
// 1.13 N·m; tip H∞ −54.8 dB on the full plant (thesis −58.2 dB). Reduced by matched-DC balanced
// truncation to 18 states the controller still stabilizes the full plant (3.53 mm, −52.6 dB);
// 16 states do not (a pole 0.55 ± 2.6j), which the check reports. Sampled at 5 kHz the loop is
// stable with a margin the tip-only design lacks.
TEST(TwoLinkHinf, JointAnglesMeasuredMeetTheThesisTarget) {
  const StateSpace full = full_plant_with_joints();
  const StateSpace reduced = bmdc(full, kJointDesignOrder);
  const JointDesign j = design_with_joints(reduced);
  const auto [t, d] = disturbance();
  const LoopComparison c = compare_loops(full, reduced, j.K, kJointSignals, d, t);
  std::cout << "joint-angle design on BMDC-" << reduced.nx() << ": gamma " << j.h.gamma
            << ", controller " << j.K.nx() << " states; FCL tip H-inf "
            << c.full_closed.analysis.hinf_db[0] << " dB (thesis " << kThesisTipHinfDb << " dB)\n";
  print("FOL", c.full_open);
  print("FCL", c.full_closed);
  print("RCL", c.reduced_closed);
  expect_meets_target(c.full_closed);
  EXPECT_NEAR(c.full_closed.response.peak(0), c.reduced_closed.response.peak(0),
              0.05 * c.reduced_closed.response.peak(0));
  EXPECT_LT(c.full_closed.analysis.hinf_db[0], -50.0);

  const ControllerReduction r =
      reduce_controller(j.K, {.method = ModredMethod::match_dc, .order = 18});
  const LoopAnalysis a = analyze_loop(full, r.controller, kJointSignals);
  ASSERT_TRUE(a.stable);
  const LoopCase rc{a, simulate_loop(a.disturbance_loop, d, t)};
  print("FCL, controller reduced to 18 states", rc);
  expect_meets_target(rc);
  const StateSpace K16 =
      reduce_controller(j.K, {.method = ModredMethod::match_dc, .order = 16}).controller;
  EXPECT_FALSE(analyze_loop(full, K16, kJointSignals).stable);

  // Sampled at 5 kHz (tustin, plant zoh), where the tip-only loop sits at the rounding level
  // (|z| − 1 ≈ 1e-12): the slowest pole is now well inside (measured |z| − 1 = −1.9e-5, i.e.
  // Re s ≈ −0.1 rad/s), and the tip's H∞ within 1 dB of the continuous loop (measured −54.31
  // vs −54.83 dB: tustin's frequency warping at the modes near 1676 rad/s).
  constexpr double kClearlyInside = -1e-6;  // |z| − 1, far above the ~1e-12 rounding level
  const DiscreteLoop sampled = discretize_loop(full, j.K, kJointSignals, 2e-4);
  EXPECT_TRUE(sampled.analysis.stable);
  EXPECT_LT(sampled.analysis.worst_pole_margin, kClearlyInside);
  EXPECT_NEAR(sampled.analysis.hinf_db[0], c.full_closed.analysis.hinf_db[0], 1.0);
}

// Why modes 5–8 must be in the design model once the angles are measured: the same weights on
// the thesis's 8-state BMDC model (fastest mode ~290 rad/s) give a loop that is stable on that
// model and unstable on the full plant at a mode it lacks: the angle channels carry no roll-off,
// and modes 5 and 7 move the hinge (mode 5's θ1 row is 9.27, the tip's 1.04). Oracle: the
// closed-loop poles of both models. Measured: worst full-order pole 1.06 ± 638j (mode 5) or
// 0.78 ± 1367j (mode 7), depending on the last digits of the γ iteration (SB10FD's success at
// γ near the optimum flips with rounding: BLAS threading, or the eigenvalue routine behind the
// automatic shift, changes which).
TEST(TwoLinkHinf, JointAnglesMeasuredOnBmdc8SpillOverAtModeFive) {
  const StateSpace full = full_plant_with_joints();
  const StateSpace reduced = bmdc(full);
  const JointDesign j = design_with_joints(reduced);
  EXPECT_TRUE(analyze_loop(reduced, j.K, kJointSignals).stable);
  const LoopAnalysis on_full = analyze_loop(full, j.K, kJointSignals);
  std::cout << "joint-angle design on BMDC-8: full-order worst pole " << on_full.worst_pole << "\n";
  EXPECT_FALSE(on_full.stable);
  EXPECT_GT(std::abs(on_full.worst_pole.imag()), 400.0);  // rad/s, above the 8-state model
}

// Idea 1 of the issue, a design on the full 40-state plant (every mode in the model): it meets
// the target too (oracle: as above, on the plant it was designed for). Measured: γ 26.42, a
// 44-state controller, tip ±3.56 mm, torques 1.77 and 1.13 N·m, tip H∞ −53.2 dB (before hinfsyn
// took the achieved norm as its upper bound, SB10FD's numerical failures at achievable γ on this
// wide-band plant ended the bisection at γ ≈ 1e5 with a controller reaching 35.0; the γ reached
// depends on the last digits of SB10FD's results: 26.4–28.5 between BLAS threadings and
// eigenvalue routines, all meeting the target). Balanced truncation is fragile here (to 39 states
// a real closed-loop pole near +1 in most runs, to 41 stable in some); matched DC keeps the loop
// stable down to 20–21 states (an order that splits a pair is rounded up), tip H∞ within 1 dB of
// the 44-state controller (−53.6 dB). Matched DC used to throw here ("nonsingular A, rcond
// 1.8e-16"): the Schur-decoupled controller is badly scaled, not singular, and
// solve_state_matrix now balances it first.
TEST(TwoLinkHinf, JointAnglesMeasuredDesignOnTheFullPlant) {
  const StateSpace full = full_plant_with_joints();
  const JointDesign j = design_with_joints(full);
  const auto [t, d] = disturbance();
  const LoopAnalysis a = analyze_loop(full, j.K, kJointSignals);
  const LoopCase fc{a, simulate_loop(a.disturbance_loop, d, t)};
  std::cout << "joint-angle design on the full plant: gamma " << j.h.gamma << ", closed-loop norm "
            << j.h.closed_loop_hinf.value() << ", controller " << j.K.nx() << " states\n";
  print("FCL", fc);
  expect_meets_target(fc);
  EXPECT_EQ(j.K.nx(), 44);
  const ControllerReduction matched =
      reduce_controller(j.K, {.method = ModredMethod::match_dc, .order = 20});
  EXPECT_LE(matched.controller.nx(), 21);
  const LoopAnalysis reduced = analyze_loop(full, matched.controller, kJointSignals);
  EXPECT_TRUE(reduced.stable);
  EXPECT_LT(reduced.hinf_db[0], a.hinf_db[0] + 1.0);  // within 1 dB of the 44-state controller
}

// A low-pass tip weight (6000/m at DC, 600 at 10 rad/s, 60 at high frequency) on the same
// joint-angle plant: on A + 2.5e-5·I (the automatic shift: half the decay of the 1 rad/s mode)
// SB10FD fails at every γ up to 1e40 ("the X-Riccati equation has no stabilizing solution"),
// though the problem is regular (quell's assumption check passes); with the rigid mode the
// X-Hamiltonian has eigenvalues ±ε. hinfsyn then designs on 10ε (oracles: the closed-loop poles
// of the unshifted plant, all with Re ≤ −10ε; its H∞ norm by norm_hinf against γ). Measured:
// γ 15.9, tip 6.81 mm, torques 1.65 / 1.76 N·m, tip H∞ −33.6 dB — the low-pass weight asks less
// above 10 rad/s than the flat 600/m of the designs above, so it does not meet the 4 mm.
TEST(TwoLinkHinf, LowPassWeightNeedsALargerShift) {
  const StateSpace full = full_plant_with_joints();
  const StateSpace Ws = tip_only(makeweight_geometric_mean(6000.0, 10.0, 60.0));
  const JointDesign j = design_with_joints(full, Ws);
  std::cout << "low-pass Ws: gamma " << j.h.gamma << ", shift " << j.h.shift_used << "\n";
  EXPECT_NEAR(j.h.shift_used, 2.5e-4, 1e-9);
  ASSERT_FALSE(j.h.warnings.empty());
  EXPECT_THAT(j.h.warnings.front(),
              ::testing::HasSubstr("no gamma was achievable on A + 2.5e-05 I"));
  const auto [t, d] = disturbance();
  const LoopAnalysis a = analyze_loop(full, j.K, kJointSignals);
  ASSERT_TRUE(a.stable);
  EXPECT_LE(a.worst_pole.real(), -j.h.shift_used * (1.0 - 1e-6));
  EXPECT_LE(j.h.closed_loop_hinf.value(), j.h.gamma * (1.0 + 1e-6));
  print("FCL, low-pass Ws", LoopCase{a, simulate_loop(a.disturbance_loop, d, t)});
}

}  // namespace
}  // namespace two_link_hinf_test
}  // namespace quell
