// `--pose` on quell modal and quell ss (issue 20): the shipped 2L2JM (examples/two_link, joint 2
// the variable q2) at a pose against the same arm drawn bent, and the bad poses' messages.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "cli_fixture.hpp"
#include "quell_test/structures.hpp"

namespace quell {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
// The same model with its nodes placed two ways (forward kinematics vs printed cos/sin): the
// frequencies agree to the eigensolver's rounding (~1e-12 here), inside the 1e-9 of issue 20.
constexpr double kSameModel = 1e-9;

const std::string kTwoLink = "'" + kSource + "/examples/two_link/structure.yaml'";

void expect_same_frequencies(const nlohmann::json& posed, const nlohmann::json& bent) {
  ASSERT_EQ(posed.size(), bent.size());
  for (std::size_t k = 2; k < posed.size(); ++k)  // 0, 1: the rigid modes, exactly 0 in both
    EXPECT_NEAR(posed[k].get<double>() / bent[k].get<double>(), 1.0, kSameModel) << "mode " << k;
}

// Oracle: today's bent model of the 2L2JM (the nodal model drawn at θ2) has the frequencies of
// the shipped chain at pose q2 = θ2, for `quell modal` and `quell ss`.
TEST_F(CliTest, ModalAndSsAtAPoseMatchTheBentModel) {
  for (const double degrees : {30.0, 90.0}) {
    // the shipped example has 42 elements per link
    file("bent.yaml", testing::bent_two_link_yaml(42, degrees * std::numbers::pi / 180.0));
    const CliResult posed =
        quell("modal " + kTwoLink + " --modes 8 --json --pose q2=" + fmt::format("{}deg", degrees));
    const CliResult bent = quell("modal bent.yaml --modes 8 --json");
    ASSERT_EQ(posed.status, 0) << posed.err;
    ASSERT_EQ(bent.status, 0) << bent.err;
    expect_same_frequencies(nlohmann::json::parse(posed.out)["frequencies_hz"],
                            nlohmann::json::parse(bent.out)["frequencies_hz"]);
    const std::string specs = " --inputs tau=joint1:rz --outputs tip:uy --modes 6 --json";
    const CliResult ss_posed = quell("ss " + kTwoLink + specs + " --pose q2=" +
                                     fmt::format("{:.17g}", degrees * std::numbers::pi / 180));
    const CliResult ss_bent = quell("ss bent.yaml" + specs);
    ASSERT_EQ(ss_posed.status, 0) << ss_posed.err;
    ASSERT_EQ(ss_bent.status, 0) << ss_bent.err;
    expect_same_frequencies(nlohmann::json::parse(ss_posed.out)["frequencies_hz"],
                            nlohmann::json::parse(ss_bent.out)["frequencies_hz"]);
  }
}

// Oracle: the 2L2JM with joint 2 locked is one 2 m beam pinned at joint 1: its first flexible
// frequency (βL)²/(2πL²)·√(EI/ρA) with βL = 3.9266 (pinned-free, Blevins Table 8-1); `ss` keeps
// the one rigid mode.
TEST_F(CliTest, FreeJointsPerAnalysis) {
  constexpr double kMesh = 1e-4;  // 84 Hermite elements over 2 m
  const CliResult locked = quell("modal " + kTwoLink + " --modes 3 --json --free-joints none");
  ASSERT_EQ(locked.status, 0) << locked.err;
  const auto modes = nlohmann::json::parse(locked.out);
  EXPECT_EQ(modes["rigid_modes"], 1);
  const double beta_L = 3.926602312047919, L = 2.0;
  const double exact =
      beta_L * beta_L / (2 * std::numbers::pi * L * L) *
      std::sqrt(testing::kE * testing::kInertia / (testing::kRho * testing::kArea));
  EXPECT_NEAR(modes["frequencies_hz"][1].get<double>() / exact, 1.0, kMesh);
  const CliResult ss =
      quell("ss " + kTwoLink + " --inputs joint1:rz --outputs tip:uy --json --free-joints none");
  ASSERT_EQ(ss.status, 0) << ss.err;
  EXPECT_EQ(nlohmann::json::parse(ss.out)["rigid_modes"], 1);
  const CliResult free = quell("modal " + kTwoLink + " --modes 3 --json --free-joints q2");
  ASSERT_EQ(free.status, 0) << free.err;
  EXPECT_EQ(nlohmann::json::parse(free.out)["rigid_modes"], 2);
}

// Oracle: docs/cli.md — a bad pose is one line on stderr naming the joint, the value and the
// range, exit 2.
TEST_F(CliTest, BadPoseIsOneLineAndExitTwo) {
  const auto expect_bad = [&](const std::string& args, const std::string& message) {
    const CliResult run = quell(args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_THAT(run.err, HasSubstr(message)) << args;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_TRUE(run.out.empty()) << args;
  };
  expect_bad("modal " + kTwoLink + " --pose q2=200deg",
             "q2 = 200 deg is outside its range [-180 deg, 180 deg]");
  expect_bad("modal " + kTwoLink + " --pose q3=1", "unknown joint 'q3' (did you mean 'q2'?)");
  expect_bad("modal " + kTwoLink + " --pose q2=30grad", "'30grad'");
  expect_bad("ss " + kTwoLink + " --inputs joint1:rz --outputs tip:uy --pose q2", "NAME=VALUE");
  expect_bad("modal " + kTwoLink + " --free-joints q9", "free joints: unknown joint 'q9'");
  expect_bad("ss '" + kSource +
                 "/examples/two_link/twolink_modes.csv' --inputs a=hinge_rot"
                 " --outputs t=tip_disp --pose q2=0",
             "need a structure file");
}

}  // namespace
}  // namespace quell
