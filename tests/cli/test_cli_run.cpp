// End-to-end tests of `quell run` on the example case files: the key numbers of results.json
// against the thesis's qualitative results and the acceptance figures of the earlier issues, the
// files of the report, and bad case files (exit 2, file:line:column: field, nothing left behind).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

const std::string kSource = QUELL_SOURCE_DIR;

std::string example_case(const std::string& name) {
  return "'" + kSource + "/examples/" + name + "/case.yaml'";
}

nlohmann::json results(const fs::path& out) {
  std::ifstream in(out / "results.json");
  return nlohmann::json::parse(in);
}

// The normalized RMS of `model` in the comparison table.
double normalized_rms(const nlohmann::json& r, const std::string& model) {
  for (const auto& row : r["comparison"]["normalized_rms"])
    if (row["model"] == model) return row["normalized_rms"].get<double>();
  ADD_FAILURE() << "no model " << model;
  return 0.0;
}

// Oracles: matched DC keeps the DC gain (rounding level, thesis eq. 3-46); BMDC beats the
// Truncated model against the Newmark reference and the full model is closest (the thesis's
// Table 3.4 result); the LQG designed on the 4-state model stabilizes the full 40-state model
// and lowers the disturbance-to-tip H∞ norm by ≥ 20 dB (issue 5's cantilever target), the same
// 27.9 dB that tests/control/test_cantilever_lqr.cpp finds through the library.
TEST_F(CliTest, RunCantileverCase) {
  const CliResult run = quell("run " + example_case("cantilever") + " -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("out/report.html"));
  EXPECT_THAT(run.err, HasSubstr("run: [5/5] report"));
  const nlohmann::json r = results(dir_ / "out");
  EXPECT_EQ(r["model"]["states"], 40);
  EXPECT_EQ(r["reduction"]["order"], 4);
  EXPECT_LT(r["reduction"]["dc_gain_error"].get<double>(), 1e-12);
  EXPECT_LE(r["reduction"]["hinf_error"].get<double>(),
            r["reduction"]["error_bound"].get<double>());
  EXPECT_LT(normalized_rms(r, "full"), normalized_rms(r, "reduced"));
  EXPECT_LT(normalized_rms(r, "reduced"), normalized_rms(r, "truncated"));
  EXPECT_TRUE(r["controller"]["stable_on_full"].get<bool>());
  EXPECT_GE(r["controller"]["reduction_db"].get<double>(), 20.0);
  EXPECT_LT(r["controller"]["peak_closed"].get<double>(),
            r["controller"]["peak_open"].get<double>());
  for (const char* file : {"report.html", "results.json", "full.mat", "reduced.mat",
                           "truncated.mat", "controller.mat", "closed_loop.mat", "reference.csv",
                           "responses.csv", "hsv.svg", "tip.svg", "closed_loop.svg"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / file)) << file;
  std::ifstream html(dir_ / "out" / "report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), {});
  EXPECT_EQ(page.find("<img"), std::string::npos);  // figures inline: self-contained
  EXPECT_THAT(page, HasSubstr("<svg"));
}

// Oracle: the thesis's Table 3.5/3.6 result — BMDC far closer to the Newmark reference than the
// modal Truncated model of the same order (2L2JM: 8 states, 5-DOF: 10 states with modes 1, 2, 4
// kept rigid, as the thesis does).
TEST_F(CliTest, RunManipulatorCases) {
  for (const std::string name : {"two_link", "five_dof"}) {
    const CliResult run = quell("run " + example_case(name) + " -o " + name);
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json r = results(dir_ / name);
    EXPECT_LT(normalized_rms(r, "reduced"), 0.8 * normalized_rms(r, "truncated")) << name;
    EXPECT_LT(normalized_rms(r, "full"), 0.1) << name;
  }
  EXPECT_EQ(results(dir_ / "five_dof")["reduction"]["rigid_states"], 6);
}

// Oracle: the message names the file, line, column and field, suggests the valid key, and no
// output directory (or temporary one) is left behind.
TEST_F(CliTest, RunRejectsATypoAndLeavesNothing) {
  fs::copy_file(kSource + "/examples/two_link/twolink_modes.csv", dir_ / "modes.csv");
  file("bad.yaml",
       "model:\n  source: modes.csv\n  inputs: [tau1=hinge_rot]\n  outptus: [tip=tip_disp]\n");
  const CliResult run = quell("run bad.yaml -o out");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err,
              HasSubstr("bad.yaml:4:3: model.outptus: unknown key (did you mean 'outputs'?)"));
  // bad.yaml, modes.csv and the fixture's stderr.txt: no OUT, no temporary directory.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 3);
}

TEST_F(CliTest, RunRejectsAMissingFileAndAnUnwritableOutput) {
  file("missing.yaml", "model:\n  source: nowhere.csv\n  inputs: [a=x]\n  outputs: [y=z]\n");
  const CliResult missing = quell("run missing.yaml -o out");
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("missing.yaml:2:11: model.source: no such file"));
  const CliResult unwritable = quell("run " + example_case("two_link") + " -o no/such/dir/out");
  EXPECT_EQ(unwritable.status, 2);
  EXPECT_THAT(unwritable.err, HasSubstr("the parent directory"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace quell
