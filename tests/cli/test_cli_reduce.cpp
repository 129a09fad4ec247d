// End-to-end tests of `quell hsv`, `quell balreal` and `quell reduce` on the thesis models:
// Octave's HSVs of the cantilever, the BMDC report, the thesis's rigid list for the 5-DOF arm,
// and bad input (exit 2, one line).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"
#include "quell/io/model_file.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// Oracle: GNU Octave 7.3 hsvd of the same file (tests/reduction/test_balreal.cpp lists all 40).
TEST_F(CliTest, HsvOfTheCantileverMatchesOctave) {
  const CliResult run = quell("hsv " + kCantilever + " --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  ASSERT_EQ(result["hsv"].size(), 40u);
  EXPECT_NEAR(result["hsv"][0].get<double>() / 5.1248751404796415, 1.0, 1e-8);
  EXPECT_NEAR(result["hsv"][39].get<double>() / 0.00012417299105347049, 1.0, 1e-8);
  EXPECT_EQ(result["rigid"], 0);
}

// --count: the leading values only, the same as the head of all of them (the cantilever's 40
// states take the dense path; tests/reduction/test_balred_leading.cpp covers the Krylov one).
TEST_F(CliTest, HsvCountGivesTheLeadingValues) {
  const CliResult run = quell("hsv " + kCantilever + " --count 3 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  ASSERT_EQ(result["hsv"].size(), 3u);
  EXPECT_NEAR(result["hsv"][0].get<double>() / 5.1248751404796415, 1.0, 1e-8);
  const CliResult too_many = quell("hsv " + kCantilever + " --count 41");
  EXPECT_EQ(too_many.status, 2);
  EXPECT_THAT(too_many.err, HasSubstr("--count 41 is more than the 40 states"));
}

// Oracle: the invariants of matched DC (DC gain kept) and Glover's bound; the written model keeps
// the signal names.
TEST_F(CliTest, ReduceWritesTheBmdcModelAndReports) {
  const CliResult run =
      quell("reduce " + kCantilever + " --order 4 --method matchdc -o red.mat --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["order"], 4);
  EXPECT_LE(r["dc_gain_error"].get<double>(), 1e-10);
  EXPECT_LE(r["hinf_error"].get<double>(), r["error_bound"].get<double>());
  EXPECT_FALSE(r.contains("rounded_from"));
  const StateSpace reduced = read_model(dir_ / "red.mat");
  const StateSpace full = read_model(kSource + "/examples/cantilever/cantilever.json");
  EXPECT_EQ(reduced.nx(), 4);
  EXPECT_EQ(reduced.input_names(), full.input_names());
  EXPECT_EQ(reduced.output_names(), full.output_names());
}

// Oracle: the balanced cantilever's states pair up (two near-equal HSVs per mode).
TEST_F(CliTest, ReduceRoundsAnOrderThatSplitsAPair) {
  const CliResult run = quell("reduce " + kCantilever + " --order 5 --method truncate --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["order"], 6);
  EXPECT_EQ(r["rounded_from"], 5);
  EXPECT_THAT(run.err, HasSubstr("rounded up to 6"));
}

// Oracle: thesis section 3.7 (modes 1, 2, 4 rigid, 10-state BMDC) and Appendix M's ω.
TEST_F(CliTest, FiveDofWithTheThesisRigidModes) {
  const CliResult ss = quell("ss '" + kSource +
                             "/examples/five_dof/fivedof_modes.csv' --inputs d=dof1:disturbance "
                             "m2=dof6 m3=dof7 --outputs tip=dof3 -o arm.mat");
  ASSERT_EQ(ss.status, 0) << ss.err;
  const CliResult thesis = quell("reduce arm.mat --order 10 --rigid 1,2,4 -o bmdc.json --json");
  ASSERT_EQ(thesis.status, 0) << thesis.err;
  const auto r = nlohmann::json::parse(thesis.out);
  EXPECT_EQ(r["rigid"], 3);
  EXPECT_EQ(r["rigid_modes"], nlohmann::json::array({1, 2, 4}));
  EXPECT_THAT(thesis.err, HasSubstr("mode 4 (|lambda| = 59.34 rad/s"));
  const StateSpace bmdc = read_model(dir_ / "bmdc.json");
  EXPECT_EQ(bmdc.input_group("disturbance"), std::vector<Eigen::Index>{0});
  const CliResult automatic = quell("hsv arm.mat --json");
  ASSERT_EQ(automatic.status, 0) << automatic.err;
  EXPECT_EQ(nlohmann::json::parse(automatic.out)["rigid"], 2);
}

TEST_F(CliTest, ReduceBadInputExitsTwoWithOneLine) {
  for (const std::string& args : {"reduce " + kCantilever + " --order 41 --json",
                                  "reduce " + kCantilever + " --order 4 --method foo",
                                  "reduce " + kCantilever + " --tol 0.1 --method modal",
                                  "hsv " + kCantilever + " --rigid 1,x"}) {
    const CliResult run = quell(args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << args << ": " << run.err;
  }
  EXPECT_THAT(quell("reduce " + kCantilever + " --order 41").err,
              HasSubstr("order 41 is larger than the model (40 states)"));
}

}  // namespace
}  // namespace quell
