// End-to-end tests of `quell ss`: the thesis cantilever's modal table gives the shipped Appendix K
// model; a structure file goes through quell's own modal analysis; bad specs exit 2 with one
// line naming the spec.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "cli_fixture.hpp"
#include "matrix_compare.hpp"
#include "quell/io/model_file.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// Oracle: examples/cantilever/cantilever.json, the Appendix K model generated from the same CSV
// by the rule of thesis eqs. 3-32 to 3-35 (same arithmetic: equal to the last bit but one).
TEST_F(CliTest, SsOfTheCantileverTableIsTheAppendixKModel) {
  const CliResult run = quell("ss '" + kSource +
                              "/examples/cantilever/cantilever_modes.csv' --inputs u=rot_L6 "
                              "--outputs y=tip_disp -o plant.mat --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["states"], 40);
  EXPECT_EQ(summary["rigid_modes"], 0);
  EXPECT_EQ(summary["inputs"], nlohmann::json::array({"u"}));
  EXPECT_NEAR(summary["frequencies_hz"][0].get<double>(), 8.153, 5e-4);  // thesis Table 3.2
  const StateSpace plant = read_model(dir_ / "plant.mat");
  const StateSpace reference = read_model(kSource + "/examples/cantilever/cantilever.json");
  EXPECT_TRUE(testing::matrices_near(plant.A(), reference.A(), 1e-15));
  EXPECT_TRUE(testing::matrices_near(plant.B(), reference.B(), 1e-15));
  EXPECT_TRUE(testing::matrices_near(plant.C(), reference.C(), 1e-15));
  EXPECT_EQ(plant.input_group("control"), std::vector<Eigen::Index>{0});
}

// Oracle: Euler-Bernoulli closed form of the cantilever's first frequency,
// f₁ = (1.8751²/2π)·√(EI/(ρAL⁴)) = 8.1537 Hz (Table 3.1 beam), and the documented layout:
// 2 states per mode, plus [x_b, v_b] for the absolute displacement of a base-excited tip.
TEST_F(CliTest, SsOfAStructureUsesItsModalAnalysis) {
  const CliResult run =
      quell("ss '" + kSource +
            "/examples/cantilever/structure.yaml' --modes 4 --inputs u=actuator:rz "
            "'ab=base(uy):disturbance' --outputs tip:uy 'r=tip:uy:rel' --rayleigh 0,1e-6 "
            "-o plant.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["states"], 10);
  EXPECT_EQ(summary["base_states"], 2);
  const double EI = 2e11 * 1e-8 / 12.0, rhoA = 7850 * 1e-4, beta = 1.875104068711961;
  const double f1 = beta * beta / (2 * std::numbers::pi) * std::sqrt(EI / rhoA);
  EXPECT_NEAR(summary["frequencies_hz"][0].get<double>(), f1, 1e-4 * f1);
  const StateSpace plant = read_model(dir_ / "plant.json");
  EXPECT_EQ(plant.input_group("disturbance"), std::vector<Eigen::Index>{1});
  EXPECT_EQ(plant.state_names()[8], "ab_x");
}

// Oracle: the documented failure mode — exit 2, one line on stderr naming the spec, no file.
TEST_F(CliTest, SsBadSpecsExitTwoNamingTheSpec) {
  const std::string table = "'" + kSource + "/examples/cantilever/cantilever_modes.csv'";
  for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--inputs u=nowhere --outputs tip_disp", "input 'u=nowhere'"},
           {"--inputs rot_L6 --outputs tip_disp:rel", "output 'tip_disp:disp:rel'"},
           {"--inputs 'b=base(rz)' --outputs tip_disp", "input 'b=base(rz)'"},
           {"--inputs 'base(uy)' --outputs tip_disp", "input 'base(uy)'"}}) {
    const CliResult run = quell("ss " + table + " " + args + " -o plant.mat");
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_THAT(run.err, HasSubstr(expected)) << args;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "plant.mat")) << args;
  }
  const CliResult unknown = quell("ss model.txt --inputs a --outputs b");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("got the extension '.txt'"));
}

}  // namespace
}  // namespace quell
