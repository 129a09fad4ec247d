// End-to-end tests of `quell augw`, `quell hinfsyn` and `quell mixsyn` on the thesis's 2L2JM
// (40 states from the modal table, ζ = 5e-5, a rigid mode): the files and JSON they write, the
// closed loop they report (oracle: every pole stable and the norm within γ, as the theory
// requires; the controller file's signals are P's measurement and controls), and bad input (exit 2,
// one line naming the failed condition).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"
#include "quell/io/model_file.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

const std::string kTable = "'" + kSource + "/examples/two_link/twolink_modes.csv'";
const std::string kWeights = " --ws 1000,10,0.1 --wu 0.01 --noise 1e-3";

class HinfCli : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    const CliResult ss = quell("ss " + kTable +
                               " --inputs tau1=hinge_rot d=L6_disp:disturbance tau2=middle_rot "
                               "--outputs tip=tip_disp -o G.mat");
    ASSERT_EQ(ss.status, 0) << ss.err;
  }

  // Oracle: the theory's guarantees, checked on the command's own report.
  static void expect_valid_design(const nlohmann::json& r) {
    for (const auto& pole : r["closed_loop_poles"]) EXPECT_LT(pole[0].get<double>(), 0.0);
    EXPECT_LE(r["closed_loop_hinf"].get<double>(), r["gamma"].get<double>() * (1.0 + 1e-6));
  }
};

TEST_F(HinfCli, AugwThenHinfsynWritesAStabilizingController) {
  const CliResult augw = quell("augw G.mat" + kWeights + " -o P.mat");
  ASSERT_EQ(augw.status, 0) << augw.err;
  const StateSpace P = read_model(dir_ / "P.mat");
  EXPECT_EQ(P.nx(), 41);  // 40 plant states + the first-order Ws
  EXPECT_EQ(P.input_group("control").size(), 2u);
  const CliResult run = quell("hinfsyn P.mat --nmeas 1 --ncon 2 --gamma-tol 1e-3 --json -o K.mat");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  expect_valid_design(r);
  EXPECT_EQ(r["closed_loop_poles"].size(), 82u);
  const StateSpace K = read_model(dir_ / "K.mat");
  EXPECT_EQ(K.input_names(), std::vector<std::string>{"tip"});
  EXPECT_EQ(K.output_names(), (std::vector<std::string>{"tau1", "tau2"}));
  EXPECT_EQ(K.nx(), P.nx());
}

TEST_F(HinfCli, MixsynIsAugwPlusHinfsyn) {
  const CliResult run = quell("mixsyn G.mat" + kWeights + " --json -o K.mat");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  expect_valid_design(r);
  ASSERT_EQ(quell("augw G.mat" + kWeights + " -o P.mat").status, 0);
  const auto h = nlohmann::json::parse(quell("hinfsyn P.mat --nmeas 1 --ncon 2 --json").out);
  EXPECT_DOUBLE_EQ(r["gamma"].get<double>(), h["gamma"].get<double>());
}

void expect_failure(const CliResult& run, const std::string& text) {
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr(text));
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST_F(HinfCli, BadInputExitsTwoWithOneLine) {
  ASSERT_EQ(quell("augw G.mat" + kWeights + " -o P.mat").status, 0);
  expect_failure(quell("hinfsyn P.mat --nmeas 4 --ncon 2"), "nmeas = 4 does not fit P");
  expect_failure(quell("hinfsyn P.mat --nmeas 1 --ncon 4"), "ncon = 4 does not fit P");
  expect_failure(quell("hinfsyn P.mat --nmeas 1 --ncon 2 --gamma-min 5 --gamma-max 2"),
                 "gamma bounds are inverted");
  expect_failure(quell("hinfsyn P.mat --nmeas 1 --ncon 2 --gamma-max 1e-3"),
                 "gamma_max = 0.001 is not achievable");
  expect_failure(quell("augw G.mat --ws 1000,10 -o X.mat"), "--ws: expected 1 value");
  expect_failure(quell("mixsyn G.mat --ws 1000,10,0.1 --wu 0.01"), "D21");
}

}  // namespace
}  // namespace quell
