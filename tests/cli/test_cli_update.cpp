// End-to-end tests of `quell update` (docs/cli.md): a parameter fitted to frequencies whose
// value is known in closed form, the updated structure file read back, and bad input as one
// line on stderr with exit status 2.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_fixture.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell_test/structures.hpp"

namespace quell {
namespace {

// The recovery of the library tests (tests/updating): Ceres stops at |Δcost|/cost < 1e-14.
constexpr double kRecoveryTolerance = 1e-6;

class UpdateCliTest : public CliTest {
 protected:
  // The cantilever of thesis Table 3.1 (12 elements) and, as targets, its first `count`
  // frequencies scaled by `scale`: f ∝ √E, so the fitted E is scale²·2e11 (closed form).
  void write_cantilever(int count, double scale) {
    const std::string text = testing::cantilever_yaml(12);
    file("beam.yaml", text);
    const ModalSolution modes =
        modal_analysis(fem::assemble(fem::parse_structure(text)), {.modes = count});
    std::string targets = "targets:\n";
    for (int i = 0; i < count; ++i)
      targets +=
          fmt::format("  - {{frequency: {}}}\n", scale * modes.omega(i) / (2 * std::numbers::pi));
    file("targets.yaml", targets);
  }
};

TEST_F(UpdateCliTest, FitsTheModulusTheFrequenciesImply) {
  constexpr double kScale = 1.05;
  write_cantilever(4, kScale);
  const CliResult run = quell(
      "update beam.yaml --targets targets.yaml --parameters 'materials.steel.E[1e11:4e11]' "
      "-o updated.yaml --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const double expected = kScale * kScale * 2.0e11;
  EXPECT_NEAR(r["parameters"][0]["fitted"].get<double>(), expected, kRecoveryTolerance * expected);
  EXPECT_EQ(r["parameters"][0]["scaling"], "log");
  EXPECT_TRUE(r["converged"].get<bool>());
  ASSERT_EQ(r["targets"].size(), 4u);
  for (const auto& t : r["targets"])
    EXPECT_LT(std::abs(t["error"].get<double>()), kRecoveryTolerance);
  EXPECT_EQ(r["targets"][2]["mode"], 3);
  // ∂ln f/∂ln E = 1/2 for every target: S = (1/2)·1 (4 targets), σ = √4/2 = 1.
  EXPECT_NEAR(r["singular_values"][0].get<double>(), 1.0, kRecoveryTolerance);
  // The written file holds the fitted value.
  const fem::Structure updated = fem::read_structure(dir_ / "updated.yaml");
  EXPECT_EQ(updated.materials[0].E, r["parameters"][0]["fitted"].get<double>());
}

TEST_F(UpdateCliTest, TablePrintsTheFitAndTheIdentifiability) {
  write_cantilever(3, 1.0);
  const CliResult run = quell(
      "update beam.yaml --targets targets.yaml --parameters "
      "'materials.steel.E[1e11:4e11],materials.steel.rho[5000:10000]'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("materials.steel.rho"), std::string::npos);
  EXPECT_NE(run.out.find("identifiability"), std::string::npos);
  EXPECT_NE(run.out.find("sigma 2"), std::string::npos);
}

// Oracle: the thesis's Table 3.3 (FEA-A, 37 elements per link), the worked example of
// examples/two_link/README.md: quell's updated 2L2JM within 0.1 % of each flexible frequency.
TEST_F(UpdateCliTest, TwoLinkExampleMeetsTheThesisFrequencies) {
  constexpr double kThesisAgreement = 1e-3;  // the README's table: 0.095 % at most
  const std::string example = "'" + kSource + "/examples/two_link/";
  const CliResult run = quell(
      "update " + example + "structure_update.yaml' --targets " + example +
      "update_targets.yaml' --parameters "
      "'materials.steel.E[1.5e11:2.5e11],masses[0].mass[0:0.1],masses[1].mass[0:0.1]' --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  for (const auto& t : r["targets"])
    EXPECT_LT(std::abs(t["error"].get<double>()), kThesisAgreement);
  EXPECT_NEAR(r["parameters"][0]["fitted"].get<double>() / 2.0e11, 0.998, kThesisAgreement);
}

TEST_F(UpdateCliTest, BadInputIsOneLineAndExitTwo) {
  write_cantilever(4, 1.0);
  auto expect_error = [&](const std::string& args, const std::string& message) {
    const CliResult run = quell("update beam.yaml --targets targets.yaml " + args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  };
  expect_error("--parameters 'materials.steel.E[1e11:4e11]' --modes 3",
               "4 targets, but only 3 flexible modes are computed");
  expect_error("--parameters 'materials.stel.E[1e11:4e11]'",
               "unknown material 'stel' (did you mean 'steel'?)");
  expect_error("--parameters 'materials.steel.E[4e11:1e11]'", "are empty or inverted");
  expect_error("--parameters 'materials.steel.E[2e11:2e11]'", "are empty or inverted");
  expect_error("--parameters 'materials.steel.E'", "expected PATH[LOWER:UPPER]");
  expect_error("--parameters 'materials.steel.E[1e11:x]'", "the bound 'x' is not a number");
  file("bad.yaml", "targets: [{frequency: 0}]\n");
  const CliResult run =
      quell("update beam.yaml --targets bad.yaml --parameters 'materials.steel.E[1e11:4e11]'");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("bad.yaml:1:23: targets[0].frequency: must be > 0"), std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace quell
