// NaN and Inf in every kind of file the CLI reads (issue 24): a model (.mat, which stores IEEE
// values, unlike JSON), an input time series (CSV), a structure and a case file (YAML's .nan and
// .inf), a modal table and a Matrix Market matrix. The oracle is the contract of
// docs/architecture.md, "Failure": one line on stderr that names the file, exit 2, no output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "cli_fixture.hpp"
#include "quell/io/matrix_file.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// A stable one-mode model (ω = 10 rad/s, ζ = 0.05) for the commands that need a valid one.
constexpr const char* kModeJson =
    R"({"A": [[0, 1], [-100, -1]], "B": [0, 1], "C": [1, 0], "D": 0})";

// A two-element cantilever (the structure format of docs/formats.md) with `E` for the modulus.
std::string structure_with_modulus(const std::string& E) {
  return "dimension: 2d\nmaterials:\n  steel: {E: " + E +
         ", rho: 7850}\nsections:\n  bar: {shape: rectangle, width: 0.01, height: 0.01}\n"
         "nodes:\n  a: [0, 0]\n  b: [1, 0]\nlinks:\n  beam: {from: a, to: b, material: steel, "
         "section: bar}\nsupports:\n  a: fixed\n";
}

class CliNonFiniteTest : public CliTest {
 protected:
  // Runs `args` and expects exit 2, one line naming `file` and containing `what`, no out.*.
  void expect_rejected(const std::string& args, const std::string& file_name,
                       const std::string& what) const {
    const CliResult run = quell(args);
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_THAT(run.err, HasSubstr(file_name));
    EXPECT_THAT(run.err, HasSubstr(what));
    for (const auto& entry : fs::directory_iterator(dir_))
      EXPECT_THAT(entry.path().filename().string(), ::testing::Not(::testing::StartsWith("out")));
  }
};

TEST_F(CliNonFiniteTest, NanInAMatModelNamesTheFileAndTheEntry) {
  Matrix A{{0.0, 1.0}, {-100.0, std::numeric_limits<double>::quiet_NaN()}};
  write_matrices(dir_ / "m.mat", {{"A", A},
                                  {"B", Matrix{{0.0}, {1.0}}},
                                  {"C", Matrix{{1.0, 0.0}}},
                                  {"D", Matrix::Zero(1, 1)}});
  expect_rejected("poles m.mat --json", "m.mat", "A(2,2) is nan");
}

TEST_F(CliNonFiniteTest, InfiniteSampleTimeInAMatModelIsRejected) {
  write_matrices(dir_ / "m.mat", {{"A", Matrix::Constant(1, 1, 0.5)},
                                  {"B", Matrix::Ones(1, 1)},
                                  {"C", Matrix::Ones(1, 1)},
                                  {"D", Matrix::Zero(1, 1)},
                                  {"Ts", Matrix::Constant(1, 1, HUGE_VAL)}});
  expect_rejected("poles m.mat", "m.mat", "inf");
}

TEST_F(CliNonFiniteTest, NanSampleInAnInputSeriesNamesTheFile) {
  file("mode.json", kModeJson);
  file("u.csv", "t,u1\n0,1\n0.01,nan\n0.02,1\n");
  expect_rejected("sim mode.json --input u.csv -o out.csv", "u.csv", "nan");
}

TEST_F(CliNonFiniteTest, YamlNanModulusInAStructureNamesTheField) {
  file("s.yaml", structure_with_modulus(".nan"));
  expect_rejected("modal s.yaml", "s.yaml", "E");
}

TEST_F(CliNonFiniteTest, YamlInfModulusInAStructureNamesTheField) {
  file("s.yaml", structure_with_modulus(".inf"));
  expect_rejected("modal s.yaml", "s.yaml", "E");
}

TEST_F(CliNonFiniteTest, NanFrequencyInAModalTableNamesTheFile) {
  file("t.csv", "mode,omega_rad_s,a\n1,nan,0.5\n");
  expect_rejected("modal import t.csv --dofs tip:uy=a", "t.csv", "nan");
}

TEST_F(CliNonFiniteTest, NanDampingInACaseFileNamesTheField) {
  std::ifstream in(kSource + "/examples/cantilever/case.yaml");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  text.replace(text.find("zeta: 0.02"), 10, "zeta: .nan");
  text.replace(text.find("source: cantilever_modes.csv"), 28,
               "source: " + kSource + "/examples/cantilever/cantilever_modes.csv");
  file("case.yaml", text);
  expect_rejected("run case.yaml -o out", "case.yaml", "model.zeta");
}

}  // namespace
}  // namespace quell
