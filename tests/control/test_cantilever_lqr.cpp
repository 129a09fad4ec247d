// The thesis cantilever under LQR (section 4.2, Fig. 4.2–4.6) with ζ = 0.02, as the thesis's
// section 4.2 uses, built from examples/cantilever/cantilever_modes.csv (20 modes, 40 states).
// The plant has ONE input, the moment at L/6 (rot_L6): it is the control moment, and the
// disturbance moment enters at the same point (as in the thesis, which applies the disturbance
// on the control channel), i.e. the closed loop maps d to the tip with u_total = d + u_control.
// The output is the tip displacement (tip_disp) [m].
// Weights (docs/control.md): Qy = 1e7 on the tip, R = 1 on the moment — 1 mm of tip deflection
// costs as much as 3.2 N·m of moment; chosen by sweeping Qy over 1e3..1e7 (1e6 gives 28 dB
// on the full model, short of the reduced model's 30 dB).
// Oracles: the thesis's performance claims (impulse below 1% of its peak within 2 s; tip below
// 5 mm under an arbitrary [−10, 10] N·m moment; H∞ norm reduced by ≥ 20 dB full, ≥ 30 dB BMDC)
// evaluated by quell::impulse, quell::lsim and quell::norm_hinf, and the stability of the
// full-order closed loop with a controller designed on the reduced model.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "quell/analysis/norms.hpp"
#include "quell/control/lqg.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell/simulation/time_response.hpp"
#include "quell_test/example_paths.hpp"

namespace quell {
namespace cantilever_lqr_test {
namespace {

constexpr double kZeta = 0.02;             // thesis section 4.2
constexpr double kTipWeight = 1e7;         // Qy [1/m²], see the file comment
constexpr double kImpulseDecay = 0.01;     // below 1% of the peak ...
constexpr double kDecayTime = 2.0;         // ... within 2 s
constexpr double kTipLimit = 5e-3;         // thesis target, m
constexpr double kDisturbance = 10.0;      // N·m, uniform in [−10, 10]
constexpr double kDisturbanceStep = 5e-4;  // s, the thesis's time step for Fig. 4.3
// Observer: process noise on the moment input with intensity 1 (N·m)²·s, tip sensor noise
// 1e-10 m²·s. Faster observers (Rn ≤ 1e-12) destabilize the full plant through the modes the
// 4-state model does not have (spillover; see SpilloverOfAFastObserver).
constexpr double kProcessNoise = 1.0;
constexpr double kSensorNoise = 1e-10;

StateSpace cantilever(double zeta = kZeta) {
  const ModalModel modes = read_modal_table(testing::example("cantilever/cantilever_modes.csv"));
  return modal_state_space(modes, {parse_input_spec("u=rot_L6")},
                           {parse_output_spec("tip=tip_disp")}, ModalDamping::uniform(zeta))
      .sys;
}

// The 4-state BMDC model (balanced matched-DC reduction, thesis section 3.4).
StateSpace bmdc(const StateSpace& full) {
  return reduce(full, {.method = ReductionMethod::match_dc, .order = 4}).sys;
}

Matrix scalar(double value) { return Matrix::Constant(1, 1, value); }

double decibels(double gain) { return 20.0 * std::log10(gain); }

// The full-state LQR loop from the disturbance d (at the control input) to the tip.
StateSpace state_feedback_loop(const StateSpace& plant, const Matrix& K) {
  return StateSpace(plant.A() - plant.B() * K, plant.B(), plant.C() - plant.D() * K, plant.D());
}

// max |y(t)| for t ≥ kDecayTime over the impulse peak, on a 0.1 ms grid up to 3 s.
double impulse_decay(const StateSpace& loop) {
  const Vector t = Vector::LinSpaced(30001, 0.0, 3.0);
  const Vector y = impulse(loop, t)[0].y.col(0);
  const Eigen::Index late = 20000;  // t = 2 s
  return y.tail(t.size() - late).cwiseAbs().maxCoeff() / y.cwiseAbs().maxCoeff();
}

// The largest tip displacement under a seeded uniform random moment in [−10, 10] N·m, held for
// 0.5 ms, over 10 s.
double peak_tip_under_random_moment(const StateSpace& loop) {
  std::mt19937 generator(2026);
  std::uniform_real_distribution<double> moment(-kDisturbance, kDisturbance);
  const Vector t = Vector::LinSpaced(20001, 0.0, 20000 * kDisturbanceStep);
  Matrix d = Matrix::Zero(t.size(), loop.nu());
  for (Eigen::Index k = 0; k < t.size(); ++k) d(k, 0) = moment(generator);
  return lsim(loop, d, t).y.col(0).cwiseAbs().maxCoeff();
}

double hinf_reduction_db(const StateSpace& open, const StateSpace& closed) {
  return decibels(norm_hinf(open).value) - decibels(norm_hinf(closed).value);
}

LqgDesign reduced_lqg(const StateSpace& reduced, double sensor_noise) {
  const QuadraticWeights w = output_weights(reduced, scalar(kTipWeight), scalar(1.0));
  return lqg(
      reduced,
      {.Q = w.Q, .R = w.R, .N = w.N, .Qn = scalar(kProcessNoise), .Rn = scalar(sensor_noise)});
}

// Measured: H∞ −31.8 → −70.0 dB (38.2 dB), impulse after 2 s ~1e-33 of its peak, tip 1.8 mm
// (open loop 14.7 mm), control moment within ±5.5 N·m.
TEST(CantileverLqr, FullOrderMeetsTheThesisTargets) {
  const StateSpace plant = cantilever();
  ASSERT_EQ(plant.nx(), 40);
  const LqrResult lqr_full = lqry(plant, scalar(kTipWeight), scalar(1.0));
  const StateSpace loop = state_feedback_loop(plant, lqr_full.K);
  EXPECT_LT(impulse_decay(loop), kImpulseDecay);
  EXPECT_GT(peak_tip_under_random_moment(plant), kTipLimit);  // the open loop does not
  EXPECT_LT(peak_tip_under_random_moment(loop), kTipLimit);
  EXPECT_GE(hinf_reduction_db(plant, loop), 20.0);
}

// Measured: H∞ −31.8 → −70.0 dB (38.2 dB), tip 1.6 mm on the 4-state model.
TEST(CantileverLqr, BmdcModelMeetsTheThesisTargets) {
  const StateSpace reduced = bmdc(cantilever());
  ASSERT_EQ(reduced.nx(), 4);
  const LqrResult lqr_reduced = lqry(reduced, scalar(kTipWeight), scalar(1.0));
  const StateSpace loop = state_feedback_loop(reduced, lqr_reduced.K);
  EXPECT_LT(impulse_decay(loop), kImpulseDecay);
  EXPECT_LT(peak_tip_under_random_moment(loop), kTipLimit);
  EXPECT_GE(hinf_reduction_db(reduced, loop), 30.0);
}

// State feedback on the 4 balanced states is not realizable on the 40-state plant: the reduced
// design is closed through a Kalman filter on the measured tip (LQG), around the FULL plant.
// Measured: stable (largest pole real part −48.1), H∞ −59.7 dB (27.9 dB below the open loop),
// tip 3.4 mm.
TEST(CantileverLqr, ReducedLqgStabilizesTheFullPlant) {
  const StateSpace full = cantilever();
  const LqgDesign design = reduced_lqg(bmdc(full), kSensorNoise);
  const ClosedLoop loop = close_loop(full, design.controller, {0}, {0});
  ASSERT_TRUE(loop.stable) << "largest pole real part " << loop.worst_pole_margin;
  EXPECT_EQ(loop.sys.nx(), 44);
  EXPECT_LT(impulse_decay(loop.sys), kImpulseDecay);
  EXPECT_LT(peak_tip_under_random_moment(loop.sys), kTipLimit);
  EXPECT_GE(hinf_reduction_db(full, loop.sys), 20.0);
}

// The same design with a 100× faster observer is stable on the 4-state model (separation
// principle) but not on the full plant: closing the loop around the full order is a real check.
TEST(CantileverLqr, SpilloverOfAFastObserver) {
  const StateSpace full = cantilever();
  const StateSpace reduced = bmdc(full);
  const LqgDesign design = reduced_lqg(reduced, 1e-12);
  EXPECT_TRUE(close_loop(reduced, design.controller, {0}, {0}).stable);
  EXPECT_FALSE(close_loop(full, design.controller, {0}, {0}).stable);
}

// Oracle: the relative Riccati residual and the closed-loop poles (stable). The unscaled
// Appendix K model (ζ = 5e-5, ω up to 5e4 rad/s), on which Octave's lqr fails for every tip weight
// ("after reordering, roundoff changed values", bench/compare_octave_lqr.sh).
TEST(CantileverLqr, LightlyDampedThesisModelForEveryWeight) {
  const StateSpace plant = cantilever(5e-5);
  for (const double weight : {1.0, 1e3, 1e6, 1e7}) {
    const LqrResult result = lqry(plant, scalar(weight), scalar(1.0));
    EXPECT_LE(result.residual, 1e-12) << "Qy = " << weight;
    EXPECT_LT(result.poles.real().maxCoeff(), 0.0) << "Qy = " << weight;
  }
}

}  // namespace
}  // namespace cantilever_lqr_test
}  // namespace quell
