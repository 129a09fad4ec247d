// The μ design of the 5-DOF arm (issue 19): D–K iteration (quell::musyn; Doyle 1985, Skogestad &
// Postlethwaite 2005 §8.12) on a truncated modal model of the arm with the payload, frequency and
// damping uncertainty and the 2 ms loop delay of quell_test/five_dof_uncertain.hpp and today's
// roll-off weights (docs/hinf-designs.md), the relative tip measured; compared with today's two
// H∞ designs (thesis_designs.hpp), all closed around the full 58-state plant; and a second
// design with a lighter moment weight that keeps the robustness with more tip reduction. Oracles:
// robstab's margin on the full plant with the poles of the loop at its destabilizing values; Monte
// Carlo on the full plant; the Padé-delayed loop. The numbers printed are those of docs/robust.md.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "quell/analysis/poles.hpp"
#include "quell/control/augw.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/musyn.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/wcgain.hpp"
#include "quell_test/five_dof_uncertain.hpp"
#include "quell_test/loop_numbers.hpp"
#include "quell_test/robust_performance_plant.hpp"
#include "quell_test/thesis_designs.hpp"
#include "quell_test/uncertain_loops.hpp"

namespace quell {
namespace five_dof_mu_design_test {
namespace {

using Index = Eigen::Index;
using testing::control_channels;
using testing::negated;

constexpr double kTau = testing::kFiveDofMaxDelay;
constexpr int kSamples = 200;
constexpr std::uint64_t kSeed = 2026;

constexpr Index kDesignModes = 6;  // modes 1–6 (10 states without mode 1), to 155 rad/s
// The roll-off weight on each moment, from 0.01 /(N·m) at DC to 1000 above, through the geometric
// mean at 15 rad/s (today's roll-off design: 70 rad/s; measured: 30 rad/s and 10 modes gave a
// full-plant loop unstable at the nominal, this one the margin below).
constexpr double kWuCrossover = 15.0;
// The performance weight on the relative tip: 10 /m, today's 2·10⁴ /m divided by its γ ≈ 2000,
// so that μ ≈ 1 asks for about today's tip level on the whole uncertainty set; the moment
// weight's DC gain 0.01 /(N·m).
struct DesignWeights {
  double We = 10.0;
  double Wu_dc = 0.01;
};
// The trade-off's better point (docs/robust.md "A better trade-off"): 4× the tip weight and a
// 100× lighter moment weight below the crossover.
constexpr DesignWeights kLightMoments{.We = 40.0, .Wu_dc = 1e-4};

// The D–K plant: the uncertain arm of kDesignModes modes with the delay cover, and the
// robust-performance block [d̃; n] ← [We·tip_rel; Wu m], noise through today's Wn.
StateSpace design_plant(const DesignWeights& weights = {}) {
  const UncertainModel arm =
      testing::uncertain_five_dof(kDesignModes, testing::kFiveDofUncertainty);
  const Index R = arm.perturbation_size();
  const StateSpace P = testing::with_moment_delay(arm, kTau).P;
  const StateSpace Wu = testing::unit_input_realization(
      makeweight_geometric_mean(weights.Wu_dc, kWuCrossover, 1000.0, 2));
  return testing::robust_performance_plant(
      P, R + 2, 1, 1,
      {.We = testing::diagonal_gain(Vector::Constant(1, weights.We)),
       .Wu = diagonal_weight({Wu, Wu}),
       .Wn = makeweight_geometric_mean(1e-5, 150.0, 1.0),
       .disturbance_scale = 2000.0});
}

// Δ's structure for an arm: its real parameters, the delay (a repeated complex scalar on both
// moments) and, with performance, the full complex block [d̃; n] ← [We e; Wu u].
BlockStructure blocks_of(const UncertainModel& arm, bool performance) {
  BlockStructure blocks = arm.blocks();
  blocks.push_back({.kind = BlockKind::repeated_complex, .rows = 2, .cols = 2});
  if (performance) blocks.push_back({.kind = BlockKind::full_complex, .rows = 2, .cols = 3});
  return blocks;
}

// The robust stability margin of K (u = K y) around `arm` (control channels) with the delay
// cover, on the log grid and the loop's own damped frequencies (testing::modal_grid).
RobustStabilityMargin mixed_margin(const UncertainModel& arm, const StateSpace& K) {
  const StateSpace M = lft(testing::with_moment_delay(arm, kTau).P, K);
  return robstab(M, blocks_of(arm, false), {.frequencies = testing::modal_grid(M)});
}

const LoopSignals kSignals{
    .disturbances = {0}, .controls = {1, 2}, .measured = {1}, .performance = {0}};

testing::LoopNumbers nominal_numbers(const UncertainModel& arm, const StateSpace& K) {
  return testing::loop_numbers(instantiate(arm, testing::nominal_values(arm)), K, kSignals,
                               testing::held_uniform_disturbance(2000.0, 0.01, 5e-4, 2.0));
}

// The full plant at the corners of the payload and of mode 4's frequency, the rest nominal, with
// and without the 2 ms delay (poles; the Padé factor of kDelayPadeOrder): 12 plants.
void expect_stable_at_corners(const UncertainModel& loop_full, const StateSpace& K) {
  const std::vector<double> nominal = testing::nominal_values(loop_full);
  for (const double payload : {0.0, 1.0, 2.0})
    for (const double w4 : {loop_full.parameters[2].lower, loop_full.parameters[2].upper})
      for (const double delay : {0.0, kTau}) {
        std::vector<double> v = nominal;
        v[0] = payload, v[2] = w4;
        EXPECT_EQ(stability(testing::loop_at(loop_full, K, v, delay)), Stability::stable)
            << payload << " kg, w4^2 " << w4 << ", delay " << delay;
      }
}

TEST(FiveDofMuDesign, HoldsOnTheFullPlantWhereTodaysDesignsFail) {
  const UncertainModel design_arm =
      testing::uncertain_five_dof(kDesignModes, testing::kFiveDofUncertainty);
  const MusynResult r = musyn(design_plant(), blocks_of(design_arm, true), 1, 2,
                              {.frequencies = logspace_frequencies(0.1, 1e4, 100), .order = 2});
  for (const MusynIteration& it : r.history)
    std::cout << "5-DOF D-K: gamma " << it.gamma << ", peak mu " << it.peak_mu << " at "
              << it.peak_frequency << " rad/s, " << it.controller_states << " states\n";
  std::cout << "best iteration " << r.best << ", stop " << to_string(r.stop) << "\n";
  EXPECT_LT(r.peak_mu, r.history[0].peak_mu);
  const StateSpace& K = r.K;

  const UncertainModel full =
      testing::uncertain_five_dof(testing::kFiveDofAllModes, testing::kFiveDofUncertainty);
  const UncertainModel loop_full = control_channels(full);
  const RobustStabilityMargin m = mixed_margin(loop_full, K);
  std::cout << "mu design on the full plant, payload + modes + delay: margin [" << m.lower << ", "
            << m.upper << "] at " << m.critical_frequency << " rad/s\n";
  // The second method: the full plant at the corners of the payload and of mode 4's frequency,
  // the rest nominal, with and without the 2 ms delay (poles; the Padé factor of order 6).
  expect_stable_at_corners(loop_full, K);
  const MonteCarloResult mc =
      monte_carlo(loop_full, negated(K), {.samples = kSamples, .seed = kSeed});
  const int with_delay = testing::stable_with_delay(loop_full, K, kSamples, kSeed, kTau);
  std::cout << "Monte Carlo on the full plant: " << mc.stable_count << "/" << kSamples
            << " stable, " << with_delay << "/" << kSamples << " with a delay in [0, 2 ms]\n";
  EXPECT_EQ(with_delay, kSamples);

  // The worst-case gain d → relative tip over payload, frequencies and damping (no delay: wcgain
  // takes real parameters), against the nominal: m per N of base force.
  const WorstCaseGain g = wcgain(full, negated(K));
  std::cout << "wcgain d -> tip_rel: nominal " << 20 * std::log10(g.nominal) << " dB, worst ["
            << 20 * std::log10(g.lower) << ", " << 20 * std::log10(g.upper) << "] dB at "
            << g.lower_frequency << " rad/s, payload " << g.worst[0] << " kg\n";
  EXPECT_GE(g.lower, g.nominal);
  EXPECT_LE(g.lower, g.upper);

  const testing::LoopNumbers mu = nominal_numbers(full, K);
  const testing::LoopNumbers roll_off =
      nominal_numbers(full, testing::five_dof_hinf(false).controller);
  testing::print("mu design, nominal", mu);
  testing::print("roll-off H-inf, nominal", roll_off);
  std::cout << "controller states: mu " << K.nx() << "\n";
  EXPECT_TRUE(mu.stable);
}

// The trade-off's better point: a 100× lighter moment weight below 15 rad/s and 4× the tip
// weight. D–K's best is its first K step (the scaled steps raise μ's peak), a 17-state controller
// that keeps the robust stability of the set (the 12 corner plants by poles, Monte Carlo 200/200
// with a delay in [0, 2 ms]) and cuts the tip's RMS by −15.2 dB in simulation against the open
// loop (the first design: −5.6 dB).
TEST(FiveDofMuDesign, LighterMomentWeightKeepsRobustnessWithMoreReduction) {
  const UncertainModel design_arm =
      testing::uncertain_five_dof(kDesignModes, testing::kFiveDofUncertainty);
  const MusynResult r = musyn(design_plant(kLightMoments), blocks_of(design_arm, true), 1, 2,
                              {.frequencies = logspace_frequencies(0.1, 1e4, 100), .order = 2});
  for (const MusynIteration& it : r.history)
    std::cout << "5-DOF D-K, light moments: gamma " << it.gamma << ", peak mu " << it.peak_mu
              << " at " << it.peak_frequency << " rad/s, " << it.controller_states << " states\n";
  const StateSpace& K = r.K;
  const UncertainModel loop_full = control_channels(
      testing::uncertain_five_dof(testing::kFiveDofAllModes, testing::kFiveDofUncertainty));
  expect_stable_at_corners(loop_full, K);
  const int with_delay = testing::stable_with_delay(loop_full, K, kSamples, kSeed, kTau);
  std::cout << "Monte Carlo on the full plant: " << with_delay << "/" << kSamples
            << " stable with a delay in [0, 2 ms]\n";
  EXPECT_EQ(with_delay, kSamples);
  const testing::LoopNumbers n = nominal_numbers(
      testing::uncertain_five_dof(testing::kFiveDofAllModes, testing::kFiveDofUncertainty), K);
  testing::print("mu design, light moments, nominal", n);
  ASSERT_TRUE(n.stable);
  EXPECT_LT(n.tip_rms_db, -14.0);  // measured −15.19 dB; the first design −5.56 dB
}

}  // namespace
}  // namespace five_dof_mu_design_test
}  // namespace quell
