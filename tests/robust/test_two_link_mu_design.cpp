// The μ design of the 2L2JM (issue 19): D–K iteration (quell::musyn; Doyle 1985, Skogestad &
// Postlethwaite 2005 §8.12) on the 8-mode model with the tip payload 0–0.2 kg and the hinge-2
// stiffness ±50 % (quell_test/two_link_uncertain.hpp), today's roll-off weight Wu on the torques
// and the tip weighted 250 /m, the tip and the joint angles measured; compared with today's
// roll-off H∞ design (thesis_designs.hpp, docs/hinf-designs.md), both closed around the full
// 40-state plant. Oracles: robstab's margin on the design model; the closed-loop poles of the
// full plant rebuilt at the payloads where today's design fails (a second method, independent of
// μ); Monte Carlo on the full plant. The numbers printed are those of docs/robust.md.
#include <gtest/gtest.h>

#include <iostream>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/control/loop_analysis.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/musyn.hpp"
#include "quell/robust/robstab.hpp"
#include "quell_test/loop_numbers.hpp"
#include "quell_test/thesis_designs.hpp"
#include "quell_test/thesis_models.hpp"
#include "quell_test/two_link_uncertain.hpp"
#include "quell_test/uncertain_loops.hpp"

namespace quell {
namespace two_link_mu_design_test {
namespace {

using Index = Eigen::Index;
using testing::control_channels;
using testing::LoopNumbers;
using testing::negated;
using testing::print;
using testing::worst_sample;

constexpr Index kModes = 20;       // the full-order 40-state plant
constexpr Index kDesignModes = 8;  // modes 1–8 (to 1676 rad/s), as the joint-angle H∞ design
// The payload from which today's roll-off design is unstable (k₂ nominal), measured by the
// bisection of test_two_link_robust.cpp: 0.039 kg.
constexpr double kNominalDesignFails = 0.039;
constexpr int kSamples = 200;
constexpr std::uint64_t kSeed = 2026;

// Outputs [e; tip; θ1; θ2] of the uncertain arm, inputs [d; τ1; τ2].
UncertainModel uncertain_arm(Index modes) {
  return testing::uncertain_two_link(testing::two_link_second_order(
      modes, {"e=tip_disp", "tip=tip_disp", "theta1=hinge_rot", "theta2=middle_rot"}));
}

// d → [e; τ1; τ2] of the arm at the parameter values under K, measuring `measured`.
const LoopSignals kMuSignals{
    .disturbances = {0}, .controls = {1, 2}, .measured = {1, 2, 3}, .performance = {0}};
const LoopSignals kTipOnlySignals{
    .disturbances = {0}, .controls = {1, 2}, .measured = {1}, .performance = {0}};

// The thesis's ±10 N held 10 ms over 2 s on the 0.5 ms grid.
LoopNumbers loop_numbers(const StateSpace& arm, const StateSpace& K, const LoopSignals& signals) {
  return testing::loop_numbers(arm, K, signals,
                               testing::held_uniform_disturbance(10.0, 0.01, 5e-4, 2.0));
}

TEST(TwoLinkMuDesign, HoldsOnTheFullPlantWhereTheNominalDesignFails) {
  const StateSpace P = testing::two_link_roll_off_plant(kDesignModes);
  const BlockStructure blocks = parse_block_structure(testing::kTwoLinkBlocks);
  // Scales of order 2 (measured on the same grid: order 3 gives a 32-state controller, margin
  // 1.36, tip −31.8 dB; order 4's iteration 1 leaves the design model's centre unstable).
  const MusynResult r =
      musyn(P, blocks, 3, 2, {.frequencies = logspace_frequencies(0.1, 1e4, 100), .order = 2});
  for (const MusynIteration& it : r.history)
    std::cout << "2L2JM roll-off D-K: gamma " << it.gamma << ", peak mu " << it.peak_mu << " at "
              << it.peak_frequency << " rad/s, " << it.controller_states << " states\n";
  std::cout << "best iteration " << r.best << ", stop " << to_string(r.stop) << " "
            << r.stop_message << "\n";
  const StateSpace& K = r.K;

  // Robust stability over the whole ranges on the design model: margin ≥ 1.
  // K on the last outputs and inputs [θ; τ]: robstab leaves the channel d → e aside.
  const PhysicalRobustStability design = robstab(uncertain_arm(kDesignModes), negated(K));
  const PhysicalRobustStability full = robstab(uncertain_arm(kModes), negated(K));
  std::cout << "mu design robust stability margin: design model [" << design.margin.lower << ", "
            << design.margin.upper << "], full plant [" << full.margin.lower << ", "
            << full.margin.upper << "]\n";
  EXPECT_GE(design.margin.lower, 1.0);

  // The second method: the full plant rebuilt at the payloads where today's design fails, and at
  // the corners of the ranges, closed with each controller; stability by the loop's poles.
  const UncertainModel arm = uncertain_arm(kModes);
  const testing::ThesisDesign today = testing::two_link_hinf();
  // Today's is unstable from kNominalDesignFails at k₂ ≥ 1 (any stiffening alone destabilizes it).
  for (const double payload : {kNominalDesignFails, 0.1, 0.2})
    for (const double k2 : {0.5, 1.0, 1.5}) {
      const StateSpace plant = instantiate(arm, {payload, k2});
      EXPECT_EQ(stability(lft(subsystem(plant, {1, 2, 3}, {1, 2}), K)), Stability::stable)
          << payload << " kg, k2 " << k2;
      if (k2 >= 1.0) {
        EXPECT_NE(stability(lft(subsystem(plant, {1}, {1, 2}), today.controller)),
                  Stability::stable)
            << payload << " kg, k2 " << k2;
      }
    }

  // Monte Carlo on the full plant, and the tip and torques at the nominal and the worst sample.
  const UncertainModel tip_only = testing::uncertain_two_link(
      testing::two_link_second_order(kModes, {"e=tip_disp", "tip=tip_disp"}));
  const MonteCarloResult mu_mc = monte_carlo(arm, negated(K), {.samples = kSamples, .seed = kSeed});
  const MonteCarloResult today_mc =
      monte_carlo(tip_only, negated(today.controller), {.samples = kSamples, .seed = kSeed});
  std::cout << "Monte Carlo on the full plant: mu design " << mu_mc.stable_count << "/" << kSamples
            << ", today's " << today_mc.stable_count << "/" << kSamples << " stable\n";
  EXPECT_EQ(mu_mc.stable_count, kSamples);
  const std::vector<double> nominal = {0.0, 1.0};
  const std::vector<double> mu_worst = worst_sample(mu_mc), today_worst = worst_sample(today_mc);
  std::cout << "worst samples: mu design " << mu_worst[0] << " kg, k2 " << mu_worst[1]
            << "; today's " << today_worst[0] << " kg, k2 " << today_worst[1] << "\n";
  print("mu design, nominal", loop_numbers(instantiate(arm, nominal), K, kMuSignals));
  print("mu design, worst sample", loop_numbers(instantiate(arm, mu_worst), K, kMuSignals));
  print("today's, nominal",
        loop_numbers(instantiate(tip_only, nominal), today.controller, kTipOnlySignals));
  print("today's, worst sample",
        loop_numbers(instantiate(tip_only, today_worst), today.controller, kTipOnlySignals));
}

}  // namespace
}  // namespace two_link_mu_design_test
}  // namespace quell
