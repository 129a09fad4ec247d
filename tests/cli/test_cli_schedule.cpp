// `quell schedule` (docs/schedule.md) end to end: a schedule whose frozen loops are not all stable
// exits 1 with its result printed and one line naming the unstable poses and their margins; a
// schedule over two variables. Oracles: the spillover of tests/schedule (the 6-mode design around
// the 12-mode 2L2JM is unstable at q2 = 0, Balas 1978), the loops of the command's own JSON for
// the line; the refined grid's size and points, and the stability of tests/schedule's q2 × q3
// schedule of examples/three_link.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_fixture.hpp"

namespace quell {
namespace {

const std::string kTwoLink = "schedule '" + kSource +
                             "/examples/two_link/structure.yaml' --inputs tau1=joint1:rz "
                             "'tau2=torque(link2@0:rz,joint2:rz)' --outputs tip:uy joint1:rz "
                             "link2@0:rz --zeta 0.005 --q-output 1e4 --rn 1e-6";

TEST_F(CliTest, ScheduleWithUnstableFrozenLoopsExits1NamingThem) {
  const CliResult run = quell(kTwoLink + " --modes 12 --between 0 --poses q2=0:30:90deg --json");
  ASSERT_EQ(run.status, 1) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_FALSE(result["stable"].get<bool>());
  std::size_t unstable = 0;
  std::string first;
  for (const auto& loop : result["loops"])
    if (!loop["stable"].get<bool>() && unstable++ == 0)
      first = fmt::format("q2 = {} deg (max Re λ = {:.6g})",
                          std::round(loop["value"].get<double>() * 180.0 / std::numbers::pi),
                          loop["worst_pole_margin"].get<double>());
  ASSERT_GE(unstable, 1u);
  EXPECT_TRUE(result["loops"][0]["stable"] == false) << "q2 = 0: the spillover of tests/schedule";
  EXPECT_EQ(
      run.err.rfind(
          fmt::format("quell: schedule q2: {} of 4 frozen loops unstable: {}", unstable, first), 0),
      0u)
      << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  // the same schedule on the design's 6 modes: stable, exit 0
  const CliResult stable = quell(kTwoLink + " --modes 6 --between 0 --poses q2=0:30:90deg");
  EXPECT_EQ(stable.status, 0) << stable.err;
  EXPECT_NE(stable.out.find("all stable"), std::string::npos) << stable.out;
}

// --margins: the multi-loop disk margin at each grid pose (> 0 for the stable loops, 0 for the
// unstable one at q2 = 0 with the 12-mode plant).
TEST_F(CliTest, ScheduleReportsTheDiskMarginsAtTheGridPoses) {
  for (const auto& [modes, stable_at_0] : {std::pair{6, true}, std::pair{12, false}}) {
    const CliResult run = quell(kTwoLink + " --modes " + std::to_string(modes) +
                                " --between 0 --poses q2=0:30:90deg --margins --json");
    ASSERT_EQ(run.status, stable_at_0 ? 0 : 1) << run.err;
    const nlohmann::json result = nlohmann::json::parse(run.out);
    ASSERT_EQ(result["margins"].size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      const nlohmann::json& m = result["margins"][k];
      EXPECT_NEAR(m["values"][0].get<double>(), double(k) * std::numbers::pi / 6, 1e-12);
      // a stable loop has α > 0; the unstable one α = 0
      EXPECT_EQ(m["DiskMargin"].get<double>() > 0.0, result["loops"][k]["stable"].get<bool>())
          << m.dump();
    }
  }
}

TEST_F(CliTest, ScheduleOverTwoVariablesChecksTheGridInEveryDirection) {
  const std::string arm = "schedule '" + kSource +
                          "/examples/three_link/structure.yaml' --inputs tau1=joint1:rz "
                          "'tau2=torque(link2@0:rz,joint2:rz)' "
                          "'tau3=torque(link3@0:rz,joint3:rz)' --outputs tip:uy joint1:rz "
                          "link2@0:rz link3@0:rz --zeta 0.005 --q-output 1e4 --rn 1e-6 --modes 7 "
                          "--design-modes 7 --between 1";
  const CliResult run = quell(arm + " --poses q2=0:15:30deg --poses q3=0:15:15deg --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result["variables"], (nlohmann::json{"q2", "q3"}));
  ASSERT_EQ(result["grids"].size(), 2u);
  EXPECT_EQ(result["grids"][0].size(), 3u);
  EXPECT_EQ(result["grids"][1].size(), 2u);
  EXPECT_FALSE(result.contains("grid"));
  EXPECT_EQ(result["controller_states"], 14);
  // (2 intervals × 2 + 1) × (1 interval × 2 + 1): the midpoints of the edges and of the cells
  ASSERT_EQ(result["loops"].size(), 15u);
  std::size_t grid_points = 0;
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& loop : result["loops"]) {
    ASSERT_EQ(loop["values"].size(), 2u);
    grid_points += loop["grid_point"].get<bool>() ? 1 : 0;
    EXPECT_TRUE(loop["stable"].get<bool>()) << loop.dump();
    worst = std::max(worst, loop["worst_pole_margin"].get<double>());
  }
  EXPECT_EQ(grid_points, 6u);
  // the centre of the first cell, q2 = q3 = 7.5°: the fifth loop (row-major, q3 fastest)
  EXPECT_NEAR(result["loops"][4]["values"][0].get<double>(), std::numbers::pi / 24, 1e-12);
  EXPECT_NEAR(result["loops"][4]["values"][1].get<double>(), std::numbers::pi / 24, 1e-12);
  EXPECT_TRUE(result["stable"].get<bool>());
  EXPECT_EQ(result["worst"]["worst_pole_margin"].get<double>(), worst);
  for (const auto& [bad, message] :
       {std::pair<std::string, std::string>{" --poses q2=0:15:30deg --poses q2=0:15:15deg",
                                            "--poses q2=0:15:15deg: q2 is scheduled twice"},
        {" --poses q2=0:15:30deg --poses q3=0:15:15deg --move-time 1",
         "--move-time: the moving arm runs over one scheduling variable, got 2 (q2 × q3)"}}) {
    const CliResult refused = quell(arm + bad);
    EXPECT_EQ(refused.status, 2) << bad;
    EXPECT_EQ(refused.err, "quell: error: " + message + "\n") << bad;
  }
}

}  // namespace
}  // namespace quell
