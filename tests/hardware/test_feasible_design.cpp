// The actuator-aware designs of issue 7 on the thesis's arms, verified in the sampled-data loop
// with saturation, sensor chain and loop delay on the FULL plants (docs/hardware.md, "Feasible
// design"). Oracles: the motor's Table 5.1 (the torque limit), the weights' closed-form DC and
// high-frequency gains, the bisection's stated stop rule, the saturated simulation itself (every
// actuator inside its envelope: the independent TorqueEnvelope check of hardware_loop), the
// unsaturated simulation of the same controller (a second run), the open loop, and
// analysis/delay_margin.hpp (the delay each design tolerates) checked by simulation one sample
// inside and one sample beyond it.
//
// Disturbances (ISO 8608 terrain, quell/vibration/iso8608.hpp, seed 2026, the band 0.1–2.83
// cycles/m: wavelengths 0.35–10 m, the part that accelerates the base):
// - 5-DOF arm: class B at 5 km/h. The free arm's base force F = M·a_b with M = 1/φ₁(dof1)² =
//   1/0.11² = 82.6 kg, the mass that mode 1 (the free-base translation, mass-normalized row
//   0.11) carries: F gives the arm's rigid translation exactly the terrain's acceleration a_b.
//   Class B at 20 km/h, or class C at 5 km/h, already drives the joints past the motor table's
//   acceleration (35 rev/s² at the motor, 2.2 rad/s² at the joint) open loop: no controller is
//   feasible there.
// - 2L2JM: class D at 20 km/h, the force on link 1 at L/6 (the thesis's disturbance input)
//   d = m₁·a_b with m₁ = 0.785 kg (steel link 1 m × 10 × 10 mm): link 1's inertial load lumped
//   at that point. Milder terrain never reaches ±2 N·m.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "quell/analysis/dcgain.hpp"
#include "quell/analysis/delay_margin.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/hardware/feasible_design.hpp"
#include "quell/hardware/motor_file.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/lti/delay.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/reduction/modred.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell/vibration/iso8608.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/spec_lists.hpp"
#include "quell_test/thesis_disturbance.hpp"

namespace quell::hardware {
namespace {

constexpr double kArmZeta = 5e-5;                         // thesis section 3.8
constexpr std::uint64_t kTerrainSeed = 2026;              // as the thesis disturbance tests
constexpr double kFiveDofTs = 1e-3;                       // s: 1 kHz, well above the 300 rad/s loop
constexpr double kTwoLinkTs = 5e-4;                       // s: the thesis's step (section 4.4)
constexpr double kFiveDofBaseMass = 1.0 / (0.11 * 0.11);  // kg, 1/φ₁(dof1)²
constexpr double kLinkOneMass = 7850.0 * 1.0 * 1e-4;      // kg, steel 1 m × 10 mm × 10 mm
constexpr double kStudyDuration = 4.0;                    // s of terrain
constexpr double kWeightTol = 1e-9;  // dcgain of a weight built from exact gains: rounding

// [d, m2, m3] → [tip − base, the joint rates and accelerations of dof6, dof7], mode 1 (the
// free-base translation, exactly 0 in all five outputs) removed: 58 states.
StateSpace five_dof_plant() {
  const ModalModel modes = read_modal_table(testing::example("five_dof/fivedof_modes.csv"));
  const StateSpace absolute =
      modal_state_space(
          modes, testing::inputs({"d=dof1:disturbance", "m2=dof6", "m3=dof7"}),
          testing::outputs({"tip=dof3", "base=dof1", "m2_rate=dof6:vel", "m2_acc=dof6:acc",
                            "m3_rate=dof7:vel", "m3_acc=dof7:acc"}),
          ModalDamping::uniform(kArmZeta))
          .sys;
  Matrix select = Matrix::Zero(5, 6);
  select(0, 0) = 1.0;
  select(0, 1) = -1.0;
  for (int i = 1; i < 5; ++i) select(i, i + 1) = 1.0;
  return modred(series(absolute, StateSpace::gain(select)), {0, 1}, ModredMethod::truncate)
      .with_output_names({"tip_rel", "m2_rate", "m2_acc", "m3_rate", "m3_acc"})
      .with_input_groups(absolute.input_groups());
}

StateSpace two_link_plant() {
  const ModalModel modes = read_modal_table(testing::example("two_link/twolink_modes.csv"));
  return modal_state_space(
             modes, testing::inputs({"tau1=hinge_rot", "d=L6_disp:disturbance", "tau2=middle_rot"}),
             testing::outputs({"tip=tip_disp"}), ModalDamping::uniform(kArmZeta))
      .sys;
}

// The BMDC design model of the first output (docs/hinf-designs.md: 10 and 8 states).
StateSpace bmdc_design_model(const StateSpace& full, const std::vector<std::string>& inputs,
                             Eigen::Index order) {
  ReductionOptions options{.method = ReductionMethod::match_dc, .order = order};
  options.compute_hinf_error = false;
  return reduce(subsystem(full, {full.output_names()[0]}, inputs), options).sys;
}

// The terrain's base acceleration (m/s²) times `mass`: one column on t_k = k·Ts.
Matrix terrain_force(RoadClass road_class, double speed_km_h, double mass, double Ts) {
  const TimeSeries profile = iso8608_profile(
      {.road_class = road_class, .speed = speed_km_h / 3.6, .n_min = 0.1, .derivatives = true},
      {.fs = 1.0 / Ts, .duration = kStudyDuration, .name = "zb"}, kTerrainSeed);
  return mass * profile.values().col(profile.channel("zb_acc"));
}

const TorqueEnvelope& mst342c02() {
  static const TorqueEnvelope envelope(
      read_stepper_motor(testing::example("motors/mst342c02.yaml")));
  return envelope;
}

const SensorChain& bk4370_chain() {
  static const SensorChain chain =
      read_sensor_chain(testing::example("sensors/bk4370_arduino.yaml"));
  return chain;
}

// The weights of docs/hinf-designs.md in the ρ/τ form: Ws = 2·10⁴/m, Wn 10 µm → 1 m above
// 150 rad/s, Wu = (ρ/700)·S with S 1 → 10⁵ above 70 rad/s (order 2): ρ = 7 is the thesis-style
// design (Wu = 0.01 at DC). Both motors, the sensor chain and a one-sample loop delay.
FeasibleDesignProblem five_dof_problem(const StateSpace& full, Matrix disturbance) {
  return {.design_plant = bmdc_design_model(full, {"d", "m2", "m3"}, 10),
          .verification_plant = full,
          .disturbances = {"d"},
          .controls = {"m2", "m3"},
          .measured = {"tip_rel"},
          .performance = {"tip_rel"},
          .disturbance_scale = 2000.0,
          .Ws = weight_gain(2e4),
          .Wn = makeweight_geometric_mean(1e-5, 150.0, 1.0),
          .effort = {.frequency = 70.0, .hf = 1e5, .order = 2},
          .hardware = {.actuators = {{.control = "m2",
                                      .motor = mst342c02(),
                                      .rate_output = "m2_rate",
                                      .accel_output = "m2_acc"},
                                     {.control = "m3",
                                      .motor = mst342c02(),
                                      .rate_output = "m3_rate",
                                      .accel_output = "m3_acc"}},
                       .sensor = bk4370_chain(),
                       .delay_samples = 1},
          .Ts = kFiveDofTs,
          .disturbance = std::move(disturbance)};
}
constexpr double kFiveDofThesisRho = 7.0;  // Wu(0) = 7/700 = 0.01, docs/hinf-designs.md

// Ws = 250/m, Wn 10 µm → 1 m above 400 rad/s, Wu = (ρ/2)·S with S 1 → 10⁴ above 300 rad/s:
// ρ = 0.1 is the thesis-style design (Wu = 0.05 at DC). Ideal ±2 N·m actuators.
FeasibleDesignProblem two_link_problem(const StateSpace& full, Matrix disturbance) {
  return {.design_plant = bmdc_design_model(full, {"tau1", "d", "tau2"}, 8),
          .verification_plant = full,
          .disturbances = {"d"},
          .controls = {"tau1", "tau2"},
          .measured = {"tip"},
          .performance = {"tip"},
          .disturbance_scale = 10.0,
          .Ws = weight_gain(250.0),
          .Wn = makeweight_geometric_mean(1e-5, 400.0, 1.0),
          .effort = {.frequency = 300.0, .hf = 1e4, .order = 2},
          .hardware = {.actuators = {{.control = "tau1", .limit = 2.0},
                                     {.control = "tau2", .limit = 2.0}},
                       .sensor = bk4370_chain(),
                       .delay_samples = 1},
          .Ts = kTwoLinkTs,
          .disturbance = std::move(disturbance)};
}
constexpr double kTwoLinkThesisRho = 0.1;  // Wu(0) = 0.1/2 = 0.05, docs/hinf-designs.md

LoopSignals signals_of(const FeasibleDesignProblem& p) {
  return loop_signals(p.verification_plant, p.disturbances, p.controls, p.measured, p.performance);
}

StateSpace design_at(const FeasibleDesignProblem& p, double rho) {
  const HinfResult h = hinfsyn(feasible_generalized_plant(p, rho), 1, 2);
  return c2d(h.K, p.Ts, p.controller_method);
}

HardwareLoopResult run_with(const FeasibleDesignProblem& p, const StateSpace& Kd,
                            const HardwareSetup& hardware) {
  StateSpaceController k(Kd);
  return HardwareLoop(p.verification_plant, signals_of(p), p.Ts, hardware).run(k, p.disturbance);
}

// The same loop with a zero controller.
HardwareLoopResult open_loop(const FeasibleDesignProblem& p) {
  return run_with(p, StateSpace::gain(Matrix::Zero(2, 1), p.Ts), {});
}

void print_run(const char* name, const HardwareLoopResult& r) {
  std::cout << name << ": tip RMS " << r.rms(0) * 1e3 << " mm, peak " << r.peak(0) * 1e3 << " mm\n";
  for (const ActuatorReport& a : r.actuators)
    std::cout << "  " << a.control << ": peak request " << a.peak_request << ", ratio "
              << a.worst_ratio << ", saturated " << 100.0 * a.saturated_fraction << " % in "
              << a.saturation.size() << " intervals, rate " << a.peak_rate << "/" << a.max_rate
              << " rad/s, accel " << a.peak_accel << "/" << a.max_accel << " rad/s², "
              << (a.feasible ? "feasible" : "NOT feasible") << "\n";
}

bool all_feasible(const HardwareLoopResult& r) {
  return std::all_of(r.actuators.begin(), r.actuators.end(),
                     [](const ActuatorReport& a) { return a.feasible; });
}

// Oracle: Table 5.1's largest cell, 7.00 N·m at 0.5 rev/s and 5 rev/s², times the 100:1 gear.
TEST(FeasibleDesign, TorqueLimitIsTheGearedTableMaximum) {
  EXPECT_DOUBLE_EQ(torque_limit({.control = "m2", .motor = mst342c02(), .rate_output = "r"}),
                   700.0);
  EXPECT_EQ(torque_limit({.control = "tau1", .limit = 2.0}), 2.0);
  EXPECT_THROW(torque_limit({.control = "tau1"}), InvalidArgument);
}

// Oracle (closed form): the effort channel u_j → z_u,j of the generalized plant is ρ/τ_j·S(s)
// with S(0) = 1: DC gain ρ/τ_j; the other z do not depend on ρ.
TEST(FeasibleDesign, EffortWeightsScaleWithRhoOverTheTorqueLimit) {
  const FeasibleDesignProblem p = two_link_problem(two_link_plant(), Matrix::Zero(10, 1));
  for (const double rho : {0.1, 3.0}) {
    const StateSpace P = feasible_generalized_plant(p, rho);
    // inputs [d, n, tau1, tau2], outputs [z_s, z_u1, z_u2, tip]
    ASSERT_EQ(P.nu(), 4);
    ASSERT_EQ(P.ny(), 4);
    const StateSpace effort =
        subsystem(P, std::vector<Eigen::Index>{1, 2}, std::vector<Eigen::Index>{2, 3});
    const Matrix G0 = dcgain(effort);
    EXPECT_NEAR(G0(0, 0), rho / 2.0, kWeightTol);
    EXPECT_NEAR(G0(1, 1), rho / 2.0, kWeightTol);
    EXPECT_NEAR(G0(0, 1), 0.0, kWeightTol);
  }
  FeasibleDesignProblem unactuated = p;
  unactuated.hardware.actuators.pop_back();
  EXPECT_THROW(feasible_generalized_plant(unactuated, 1.0), InvalidArgument);
}

// 5-DOF arm, the thesis's own disturbance (uniform ±2 kN held at 100 Hz, seed 2026, 2 s): the
// thesis-style design asks for several times the motors' 700 N·m; once saturated (and with the
// motors' envelope), the tip moves much more than the unsaturated design promises.
TEST(FeasibleDesign, FiveDofThesisStyleDesignSaturates) {
  const testing::Disturbance thesis =
      testing::held_uniform_disturbance(2000.0, 0.01, kFiveDofTs, 2.0);
  FeasibleDesignProblem p = five_dof_problem(five_dof_plant(), thesis.d);
  const StateSpace K = design_at(p, kFiveDofThesisRho);
  HardwareSetup undelayed = p.hardware;  // its delay margin is below one sample (see below)
  undelayed.delay_samples = 0;
  const HardwareLoopResult promised = run_with(p, K, {});
  const HardwareLoopResult saturated = run_with(p, K, undelayed);
  print_run("5-DOF thesis-style, +-2 kN, unsaturated", promised);
  print_run("5-DOF thesis-style, +-2 kN, motors + sensor", saturated);
  const ActuatorReport& m2 = saturated.actuators[0];
  EXPECT_GT(m2.peak_request / 700.0, 3.0);  // about 2300 N·m asked of 700
  EXPECT_GT(m2.saturated_fraction, 0.1);
  EXPECT_FALSE(all_feasible(saturated));
  EXPECT_GT(saturated.rms(0), 2.0 * promised.rms(0));
}

// 5-DOF arm under class-B terrain at 5 km/h: the thesis-style design stays below 700 N·m but
// drives joint 2 beyond the table's acceleration; the actuator-aware design keeps both motors
// inside the envelope (torque, rate and acceleration, with the sensor chain and the delay) and
// still divides the open-loop tip RMS by a reported factor.
TEST(FeasibleDesign, FiveDofActuatorAwareDesignStaysInsideTheEnvelope) {
  const StateSpace full = five_dof_plant();
  const FeasibleDesignProblem p =
      five_dof_problem(full, terrain_force(RoadClass::B, 5.0, kFiveDofBaseMass, kFiveDofTs));
  HardwareSetup undelayed = p.hardware;  // the thesis-style delay margin is below one sample
  undelayed.delay_samples = 0;
  const HardwareLoopResult open = open_loop(p);
  const HardwareLoopResult thesis = run_with(p, design_at(p, kFiveDofThesisRho), undelayed);
  const FeasibleDesign f = design_feasible(p);
  print_run("5-DOF open loop, class B 5 km/h", open);
  print_run("5-DOF thesis-style, motors + sensor", thesis);
  ASSERT_TRUE(f.found);
  print_run("5-DOF actuator-aware", f.verification);
  std::cout << "5-DOF: rho " << f.rho << " after " << f.steps.size() << " solves, gamma "
            << f.hinf->gamma << ", tip RMS reduced " << open.rms(0) / f.verification.rms(0)
            << "x (thesis-style " << open.rms(0) / thesis.rms(0) << "x)\n";
  EXPECT_FALSE(all_feasible(thesis));
  EXPECT_GT(thesis.actuators[0].peak_accel, 1.5 * thesis.actuators[0].max_accel);
  EXPECT_TRUE(all_feasible(f.verification));
  EXPECT_FALSE(f.verification.diverged);
  EXPECT_GT(open.rms(0) / f.verification.rms(0), 2.5);
  EXPECT_GT(f.rho, kFiveDofThesisRho);
}

// 2L2JM under class-D terrain at 20 km/h with ideal ±2 N·m: the thesis-style design saturates
// joint 2; the actuator-aware design does not, and the bisection followed its stop rule.
TEST(FeasibleDesign, TwoLinkWithTwoNewtonMetresAndTheBisectionStopRule) {
  const FeasibleDesignProblem p = two_link_problem(
      two_link_plant(), terrain_force(RoadClass::D, 20.0, kLinkOneMass, kTwoLinkTs));
  const StateSpace thesis_K = design_at(p, kTwoLinkThesisRho);
  const HardwareLoopResult open = open_loop(p);
  const HardwareLoopResult promised = run_with(p, thesis_K, {});
  const HardwareLoopResult thesis = run_with(p, thesis_K, p.hardware);
  // ρ_max = 10: a much weaker controller leaves the rigid modes (ω = 0 and 1 rad/s) marginal,
  // which is not feasible (not stable).
  const FeasibleDesignOptions options{.rho_max = 10.0};
  const FeasibleDesign f = design_feasible(p, options);
  print_run("2L2JM open loop, class D 20 km/h", open);
  print_run("2L2JM thesis-style, unsaturated", promised);
  print_run("2L2JM thesis-style, +-2 N m + sensor + 1 sample delay", thesis);
  for (const DesignStep& step : f.steps)
    std::cout << "  rho " << step.rho << ": worst ratio " << step.worst_ratio << ", "
              << (step.feasible ? "feasible" : step.reason) << "\n";
  ASSERT_TRUE(f.found);
  print_run("2L2JM actuator-aware", f.verification);
  std::cout << "2L2JM: rho " << f.rho << " after " << f.steps.size() << " solves, tip RMS reduced "
            << open.rms(0) / f.verification.rms(0) << "x\n";
  EXPECT_FALSE(all_feasible(thesis));
  EXPECT_GT(thesis.actuators[1].worst_ratio, 1.1);
  EXPECT_TRUE(all_feasible(f.verification));
  EXPECT_LE(f.verification.actuators[0].peak_applied, 2.0);
  EXPECT_GT(open.rms(0) / f.verification.rms(0), 8.0);
  // The stop rule: ρ_max, ρ_min, then geometric means of the bracket [last infeasible, last
  // feasible] until it is within 1 + rho_tol or max_iterations solves.
  ASSERT_GE(f.steps.size(), 3u);
  EXPECT_EQ(f.steps[0].rho, options.rho_max);
  EXPECT_EQ(f.steps[1].rho, options.rho_min);
  double low = options.rho_min, high = options.rho_max;
  for (std::size_t i = 2; i < f.steps.size(); ++i) {
    EXPECT_NEAR(f.steps[i].rho, std::sqrt(low * high), 1e-12 * high);
    (f.steps[i].feasible ? high : low) = f.steps[i].rho;
  }
  EXPECT_EQ(f.rho, high);
  EXPECT_TRUE(high / low <= 1.0 + options.rho_tol || int(f.steps.size()) == options.max_iterations);
}

// The loop broken at the (single) measurement, in the negative-feedback form delay_margin
// takes: L = −G_yu(z) K(z), the plant sampled by zoh.
StateSpace broken_loop(const FeasibleDesignProblem& p, const StateSpace& Kd) {
  const StateSpace G = c2d(subsystem(p.verification_plant, p.measured, p.controls), p.Ts);
  return series(series(Kd, G), StateSpace::gain(-Matrix::Identity(1, 1), p.Ts));
}

// The growth of the free response after 2 s of forcing at the crossover frequency (where the
// delay margin puts the pole that crosses the unit circle), linear loop with `delay` samples and
// no hardware: the peak of the last 40 s of a 200 s run over the peak of the first 40 s after
// the forcing. A stable loop rings down (< 1), an unstable one grows (> 1; +inf when it passes
// 1 km). The poles next to the circle move by ~10⁻⁵ per sample, so the run is long.
double forced_growth(const FeasibleDesignProblem& p, const StateSpace& Kd, Eigen::Index delay,
                     double frequency) {
  const auto window = Eigen::Index(40.0 / p.Ts), forcing = Eigen::Index(2.0 / p.Ts);
  Matrix d = Matrix::Zero(5 * window, 1);
  for (Eigen::Index k = 0; k < forcing; ++k)
    d(k, 0) = p.disturbance_scale * std::sin(frequency * p.Ts * double(k));
  StateSpaceController k(Kd);
  const HardwareLoopResult r =
      HardwareLoop(p.verification_plant, signals_of(p), p.Ts, {.delay_samples = delay})
          .run(k, d, {.divergence_limit = 1e3});
  if (r.diverged) return std::numeric_limits<double>::infinity();
  return r.performance.bottomRows(window).cwiseAbs().maxCoeff() /
         r.performance.middleRows(forcing, window).cwiseAbs().maxCoeff();
}

// The largest pole radius of the sampled loop with z^{−delay} before the controller (a second
// method for the stability the simulation shows).
double largest_pole_radius(const FeasibleDesignProblem& p, const StateSpace& Kd,
                           Eigen::Index delay) {
  const StateSpace delayed = series(discrete_delay(delay, p.Ts, 1), Kd);
  return poles(disturbance_loop(c2d(p.verification_plant, p.Ts), delayed, signals_of(p)))
      .cwiseAbs()
      .maxCoeff();
}

// Oracle: delay_margin's samples d (z^{−d} stable, z^{−(d+1)} not) checked by simulation (the
// free response decays with d extra samples and grows with d + 1) and by the poles of the
// sampled loop. The thesis lab's 1 s
// delay is compared with each margin.
TEST(FeasibleDesign, DelayMarginsHoldInSimulation) {
  const StateSpace five = five_dof_plant(), two = two_link_plant();
  const FeasibleDesignProblem p5 = five_dof_problem(five, Matrix::Zero(10, 1));
  const FeasibleDesignProblem p2 = two_link_problem(two, Matrix::Zero(10, 1));
  struct Case {
    const char* name;
    const FeasibleDesignProblem& problem;
    double rho;
  };
  // The actuator-aware ρ of the two studies above (rounded).
  for (const Case& c :
       {Case{"5-DOF thesis-style", p5, kFiveDofThesisRho}, Case{"5-DOF actuator-aware", p5, 40.7},
        Case{"2L2JM thesis-style", p2, kTwoLinkThesisRho},
        Case{"2L2JM actuator-aware", p2, 0.54}}) {
    const StateSpace Kd = design_at(c.problem, c.rho);
    const DelayMargin m = delay_margin(broken_loop(c.problem, Kd));
    ASSERT_TRUE(m.closed_loop_stable) << c.name;
    ASSERT_GE(m.samples, 0) << c.name;
    const double inside = forced_growth(c.problem, Kd, m.samples, m.frequency);
    const double beyond = forced_growth(c.problem, Kd, m.samples + 1, m.frequency);
    const double radius_inside = largest_pole_radius(c.problem, Kd, m.samples);
    const double radius_beyond = largest_pole_radius(c.problem, Kd, m.samples + 1);
    std::cout << c.name << ": delay margin " << m.margin * 1e3 << " ms at " << m.frequency
              << " rad/s = " << m.samples << " samples; growth " << inside << " (d) vs " << beyond
              << " (d + 1), max |pole| 1 " << std::showpos << radius_inside - 1.0 << " vs 1 "
              << radius_beyond - 1.0 << std::noshowpos
              << "; survives the lab's 1 s: " << (m.margin > 1.0 ? "yes" : "no") << "\n";
    EXPECT_LT(radius_inside, 1.0) << c.name;
    EXPECT_GT(radius_beyond, 1.0) << c.name;
    EXPECT_LT(inside, 1.0) << c.name;
    EXPECT_GT(beyond, 1.0) << c.name;
    EXPECT_LT(m.margin, 1.0) << c.name;
  }
}

}  // namespace
}  // namespace quell::hardware
