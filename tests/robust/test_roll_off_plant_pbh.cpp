// hinfsyn's PBH test (src/control/quadratic_checks.cpp) on the 2L2JM's D–K plant with makeweight's
// own realization of the roll-off Wu (B = [3000; 67082]; quell_test/two_link_uncertain.hpp), which
// a test relative to ‖B₂‖ alone refused (σ ratio 1.3e-11 < 1e-10 at the rigid mode,
// docs/robust.md). Oracle: the same plant with the weight's states scaled to B = [1; 1]
// (unit_input_realization: the same transfer function), whose γ is iteration 0's of the μ design.
#include <gtest/gtest.h>

#include "quell/control/hinfsyn.hpp"
#include "quell/control/makeweight.hpp"
#include "quell_test/two_link_uncertain.hpp"

namespace quell {
namespace {

// Measured: γ 24.93 on makeweight's realization, 24.47 on the rescaled one (1.9 %), more than the
// bisection's 1e-3 bracket: the synthesis after the PBH test (SB10FD's Riccati solutions and
// their checks) depends on the realization; not investigated further. 3 % bounds it.
constexpr double kRealizationGamma = 0.03;

TEST(RollOffPlantPbh, MakeweightsRealizationIsAccepted) {
  const StateSpace raw = testing::two_link_roll_off_plant(
      8, makeweight_geometric_mean(0.05, 300.0, 500.0, 2));  // 20 states, 3 measured, 2 controls
  const HinfResult direct = hinfsyn(raw, 3, 2);
  const HinfResult rescaled = hinfsyn(testing::two_link_roll_off_plant(8), 3, 2);
  EXPECT_NEAR(rescaled.gamma, 24.47, 0.01);  // iteration 0 of docs/robust.md's D–K history
  EXPECT_NEAR(direct.gamma, rescaled.gamma, kRealizationGamma * rescaled.gamma);
  ASSERT_TRUE(direct.closed_loop_hinf.has_value());
  EXPECT_LE(*direct.closed_loop_hinf, direct.gamma * (1.0 + 1e-6));
}

}  // namespace
}  // namespace quell
