// End-to-end tests of `quell compare` (and `quell transient`). Oracles: a model compared with its
// own simulated response has RMS 0; a model with twice the gain differs from the reference by
// the reference itself, whose RMS the test computes from the CSV.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "quell/io/csv.hpp"

namespace quell {
namespace cli_transient_test {
namespace {

using ::testing::HasSubstr;

constexpr const char* kMode =
    R"({"A": [[0, 1], [-400, -0.8]], "B": [0, 1], "C": [1, 0], "D": 0, "InputName": ["f"],
        "OutputName": ["tip"]})";
constexpr const char* kDouble =
    R"({"A": [[0, 1], [-400, -0.8]], "B": [0, 2], "C": [1, 0], "D": 0, "InputName": ["f"],
        "OutputName": ["tip"]})";

std::string input_csv() {
  std::string csv = "t,f\n";
  for (int k = 0; k <= 400; ++k) {
    const double t = 1e-3 * k;
    csv += fmt::format("{},{}\n", t, t < 0.1 ? std::sin(60 * t) : 0.0);
  }
  return csv;
}

TEST_F(CliTest, CompareGivesTheNormalizedRmsOfEachModel) {
  file("mode.json", kMode);
  file("double.json", kDouble);
  file("u.csv", input_csv());
  ASSERT_EQ(quell("sim mode.json --input u.csv --method foh -o ref.csv").status, 0);
  const CliResult run = quell("compare ref.csv mode.json double.json --input u.csv --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result["output"], "tip");
  const TimeSeries ref = read_csv(dir_ / "ref.csv");
  const double r = std::sqrt(ref.values().col(0).squaredNorm() / double(ref.samples()));
  EXPECT_NEAR(result["models"][0]["rms"].get<double>(), 0.0, 1e-14 * r);
  EXPECT_NEAR(result["models"][1]["rms"].get<double>(), r, 1e-10 * r);
  EXPECT_DOUBLE_EQ(result["models"][1]["normalized_rms"].get<double>(), 1.0);
  const CliResult table = quell("compare ref.csv mode.json double.json --input u.csv");
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("normalized"));
}

TEST_F(CliTest, CompareNamesTheModelFileThatDoesNotFit) {
  file("mode.json", kMode);
  file("u.csv", input_csv());
  ASSERT_EQ(quell("sim mode.json --input u.csv -o ref.csv").status, 0);
  file("other.json",
       R"({"A": [[-1]], "B": [1], "C": [1], "D": 0, "InputName": ["f"], "OutputName": ["elbow"]})");
  const CliResult run = quell("compare ref.csv mode.json other.json --input u.csv --output tip");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("other.json"));
  EXPECT_THAT(run.err, HasSubstr("elbow"));
}

std::string source(const std::string& relative) {
  return std::string(QUELL_SOURCE_DIR) + "/" + relative;
}

TEST_F(CliTest, TransientOfTheCantileverStructureReachesTheStaticDeflection) {
  // Oracle: a tip force ramped slowly (2 s against an 8 Hz first mode, held 1 s, Rayleigh-damped:
  // ζ₁ = α/2ω₁ ≈ 0.1) to P deflects the tip by P L³ / (3 E I), E = 2e11 Pa, I = 0.01⁴/12 m⁴, L = 1
  // m.
  std::string csv = "t,P\n";
  for (int k = 0; k <= 3000; ++k) {
    const double t = 1e-3 * k;
    csv += fmt::format("{},{}\n", t, t < 2.0 ? 5.0 * t / 2.0 : 5.0);
  }
  file("ramp.csv", csv);
  const CliResult run = quell("transient " + source("examples/cantilever/structure.yaml") +
                              " --inputs P=tip:uy --outputs tip=tip:uy --rayleigh 10,0 "
                              "--input ramp.csv -o y.csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const TimeSeries y = read_csv(dir_ / "y.csv");
  const double EI = 2e11 * 1e-8 / 12.0, expected = 5.0 / (3.0 * EI);
  EXPECT_NEAR(y.values()(y.samples() - 1, 0), expected, 1e-3 * expected);
  EXPECT_EQ(y.names(), std::vector<std::string>{"tip"});
}

TEST_F(CliTest, TransientOfAModalTableAgreesWithTheStateSpaceModel) {
  // Two methods on the thesis's cantilever data: Newmark (trapezoidal rule, γ = 0) on the modal
  // equations vs the exact response (lsim, first-order hold) of `quell ss`'s model. The step
  // 2e-5 s resolves the modes that carry the tip response; the error is O((ωh)²).
  std::string csv = "t,u\n";
  for (int k = 0; k <= 2500; ++k) {
    const double t = 2e-5 * k;
    csv += fmt::format("{},{}\n", t, 10.0 * std::sin(300.0 * t) * (t < 0.03));
  }
  file("u.csv", csv);
  const std::string table = source("examples/cantilever/cantilever_modes.csv");
  ASSERT_EQ(quell("ss " + table + " --inputs u=rot_L6 --outputs y=tip_disp -o plant.json").status,
            0);
  ASSERT_EQ(quell("sim plant.json --input u.csv --method foh -o exact.csv").status, 0);
  const CliResult run = quell("transient " + table +
                              " --inputs u=rot_L6 --outputs y=tip_disp --gamma 0 --input u.csv "
                              "-o newmark.csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const TimeSeries exact = read_csv(dir_ / "exact.csv"), y = read_csv(dir_ / "newmark.csv");
  const double peak = exact.values().cwiseAbs().maxCoeff();
  EXPECT_LT((y.values() - exact.values()).cwiseAbs().maxCoeff(), 2e-3 * peak);
}

TEST_F(CliTest, TransientRefusesModalDampingForAStructure) {
  file("u.csv", "t,P\n0,0\n0.001,1\n");
  const CliResult run = quell("transient " + source("examples/cantilever/structure.yaml") +
                              " --inputs P=tip:uy --outputs tip=tip:uy --zeta 0.01 --input u.csv");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("--rayleigh"));
}

}  // namespace
}  // namespace cli_transient_test
}  // namespace quell
