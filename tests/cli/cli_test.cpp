// End-to-end tests of the quell command-line tool: each runs the real binary in a fresh
// directory. Oracles: the documented exit codes (0 success, 2 bad input or usage), messages that
// name the file, variable and expected vs found (docs/cli.md), no partial output files, and
// numeric results compared with closed forms.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "cli_fixture.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/model_file.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// One lightly damped mode, G(s) = 1 / (s² + 2ζω s + ω²), ω = 10, ζ = 0.02.
constexpr const char* kMode = R"({"A": [[0, 1], [-100, -0.4]], "B": [0, 1], "C": [1, 0], "D": 0})";

TEST_F(CliTest, NormHinfOfALightlyDampedModeMatchesTheClosedForm) {
  // Oracle: peak |G| = 1 / (2ζω²√(1−ζ²)) at ω√(1−2ζ²).
  file("mode.json", kMode);
  const CliResult run = quell("norm mode.json --hinf --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  const double zeta = 0.02, w = 10.0;
  EXPECT_NEAR(result["hinf"].get<double>(), 1.0 / (2 * zeta * w * w * std::sqrt(1 - zeta * zeta)),
              1e-8);
  EXPECT_NEAR(result["peak_rad_s"].get<double>(), w * std::sqrt(1 - 2 * zeta * zeta), 1e-6);
}

TEST_F(CliTest, NormH2MatchesTheClosedForm) {
  // Oracle: ‖G‖₂² = 1 / (4ζω³).
  file("mode.json", kMode);
  const CliResult run = quell("norm mode.json --h2 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NEAR(nlohmann::json::parse(run.out)["h2"].get<double>(),
              std::sqrt(1.0 / (4 * 0.02 * 1000.0)), 1e-10);
}

TEST_F(CliTest, NormOfARigidBodyModeIsTheStringInf) {
  // Oracle: 1/s² has a double pole at s = 0, so its H∞ norm is infinite, attained at 0 rad/s.
  file("rigid.json", R"({"A": [[0, 1], [0, 0]], "B": [0, 1], "C": [1, 0]})");
  const CliResult run = quell("norm rigid.json --hinf --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result["hinf"], "inf");
  EXPECT_EQ(result["peak_rad_s"].get<double>(), 0.0);
}

TEST_F(CliTest, PolesOfAModeAreTheClosedForm) {
  // Oracle: s = −ζω ± jω√(1−ζ²).
  file("mode.json", kMode);
  const CliResult run = quell("poles mode.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto p = nlohmann::json::parse(run.out)["poles"];
  ASSERT_EQ(p.size(), 2u);
  for (const auto& pole : p) {
    EXPECT_NEAR(pole[0].get<double>(), -0.2, 1e-12);
    EXPECT_NEAR(std::abs(pole[1].get<double>()), 10.0 * std::sqrt(1 - 0.0004), 1e-12);
  }
}

TEST_F(CliTest, CareOfTheDoubleIntegratorMatchesTheClosedForm) {
  // Oracle: for A = [0 1; 0 0], B = [0; 1], Q = I, R = 1: X = [√3 1; 1 √3], K = [1 √3].
  file("lq.json", R"({"A": [[0, 1], [0, 0]], "B": [0, 1], "Q": [[1, 0], [0, 1]], "R": 1})");
  const CliResult run = quell("care lq.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  const double r3 = std::sqrt(3.0);
  EXPECT_NEAR(result["X"][0][0].get<double>(), r3, 1e-12);
  EXPECT_NEAR(result["X"][0][1].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(result["K"][0][1].get<double>(), r3, 1e-12);
  EXPECT_LT(result["residual"].get<double>(), 1e-13);
}

TEST_F(CliTest, StepThroughSimMatchesTheAnalyticResponse) {
  // Oracle: unit step response of ω²/(s² + 2ζωs + ω²) with zoh input, exact at the samples:
  // y = 1 − e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t).
  file("mode.json", R"({"A": [[0, 1], [-100, -0.4]], "B": [0, 100], "C": [1, 0], "D": 0})");
  std::ostringstream csv;
  csv << "t,force\n";
  for (int k = 0; k <= 200; ++k) csv << k * 0.01 << ",1\n";
  file("u.csv", csv.str());
  const CliResult run = quell("sim mode.json --input u.csv -o y.csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const TimeSeries y = read_csv(dir_ / "y.csv");
  ASSERT_EQ(y.samples(), 201);
  EXPECT_EQ(y.names().at(0), "y1");
  const double zeta = 0.02, w = 10.0, wd = w * std::sqrt(1 - zeta * zeta);
  for (Eigen::Index k = 0; k < y.samples(); ++k) {
    const double t = y.t()(k);
    const double exact =
        1 - std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
    EXPECT_NEAR(y.values()(k, 0), exact, 1e-10) << "t = " << t;
  }
}

TEST_F(CliTest, C2dWritesADiscreteModelThatLoads) {
  // Oracle: zoh of the double integrator, Ad = [1 T; 0 1], Bd = [T²/2; T].
  file("di.json", R"({"A": [[0, 1], [0, 0]], "B": [0, 1], "C": [1, 0]})");
  const CliResult run = quell("c2d di.json --ts 0.5 --method zoh -o d.mat");
  ASSERT_EQ(run.status, 0) << run.err;
  const StateSpace d = read_model(dir_ / "d.mat");
  EXPECT_DOUBLE_EQ(d.Ts(), 0.5);
  EXPECT_NEAR(d.A()(0, 1), 0.5, 1e-15);
  EXPECT_NEAR(d.B()(0, 0), 0.125, 1e-15);
  EXPECT_NEAR(d.B()(1, 0), 0.5, 1e-15);
}

TEST_F(CliTest, BodeWritesOneRowPerFrequency) {
  // Oracle: |G(j·1)| of 1/(s + 1) is 1/√2, i.e. −3.0103 dB, phase −45°.
  file("lag.json", R"({"A": -1, "B": 1, "C": 1, "D": 0})");
  const CliResult run = quell("bode lag.json --wmin 1 --wmax 100 --points 3 -o bode.csv");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream in(dir_ / "bode.csv");
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "w_rad_s,mag_db_y1_u1,phase_deg_y1_u1");
  double w = 0, mag = 0, phase = 0;
  ASSERT_EQ(std::sscanf(first.c_str(), "%lf,%lf,%lf", &w, &mag, &phase), 3);
  EXPECT_DOUBLE_EQ(w, 1.0);
  EXPECT_NEAR(mag, -10 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(phase, -45.0, 1e-12);
}

fs::path example(const std::string& relative) {
  return fs::path(QUELL_SOURCE_DIR) / "examples" / relative;
}

TEST_F(CliTest, ModalOfTheShippedCantileverMatchesEulerBernoulli) {
  // Oracle: clamped-free Euler–Bernoulli beam, f_k = (β_k L)² / (2π L²) √(EI / ρA), with β_k L
  // the roots of cos βL cosh βL = −1 (Blevins, "Formulas for natural frequency and mode shape",
  // Table 8-1); the shipped 42-element mesh is converged to 1e-4 on the first six.
  const CliResult run =
      quell("modal '" + example("cantilever/structure.yaml").string() + "' --modes 6 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  const double E = 2.0e11, rho = 7850, b = 0.01, L = 1.0;
  const double EI = E * b * b * b * b / 12, rhoA = rho * b * b;
  const std::array<double, 6> beta_L{1.875104068711961, 4.694091132974175, 7.854757438237613,
                                     10.99554073487547, 14.13716839104647, 17.27875953208824};
  ASSERT_EQ(result["frequencies_hz"].size(), 6u);
  EXPECT_EQ(result["rigid_modes"], 0);
  for (std::size_t k = 0; k < 6; ++k) {
    const double exact = beta_L[k] * beta_L[k] / (2 * M_PI * L * L) * std::sqrt(EI / rhoA);
    EXPECT_NEAR(result["frequencies_hz"][k].get<double>() / exact, 1.0, 1e-4) << "mode " << k + 1;
    EXPECT_EQ(result["modes"][k]["kind"], "vertical");
    // Mass-normalized tip displacement of a clamped-free EB mode: 2/√(ρAL) in magnitude.
    EXPECT_NEAR(std::abs(result["modes"][k]["rows"]["tip:uy"].get<double>()),
                2.0 / std::sqrt(rhoA * L), 1e-3);
  }
}

TEST_F(CliTest, ModalOfTheTwoLinkManipulatorHasTwoRigidModes) {
  // Oracle: a pinned base joint and a free hinge are two mechanisms (thesis section 3.2).
  const CliResult run =
      quell("modal '" + example("two_link/structure.yaml").string() + "' --modes 4 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result["rigid_modes"], 2);
  EXPECT_EQ(result["frequencies_hz"][0].get<double>(), 0.0);
  EXPECT_EQ(result["frequencies_hz"][1].get<double>(), 0.0);
  EXPECT_EQ(result["modes"][1]["kind"], "rigid");
  EXPECT_GT(result["frequencies_hz"][2].get<double>(), 1.0);
}

TEST_F(CliTest, FeExportWritesMatricesOfTheRightSize) {
  // Oracle: 42 elements, clamped base: 42 free nodes × 3 DOFs (ux, uy, rz) = 126.
  const CliResult run =
      quell("fe export '" + example("cantilever/structure.yaml").string() + "' -o fe");
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* name : {"K.mtx", "M.mtx"}) {
    std::ifstream in(dir_ / "fe" / name);
    std::string line;
    std::getline(in, line);
    EXPECT_THAT(line, HasSubstr("%%MatrixMarket matrix coordinate real"));
    while (in.peek() == '%') std::getline(in, line);
    int rows = 0, cols = 0;
    in >> rows >> cols;
    EXPECT_EQ(rows, 126) << name;
    EXPECT_EQ(cols, 126) << name;
  }
  std::ifstream dofs(dir_ / "fe" / "dofs.txt");
  EXPECT_EQ(std::count(std::istreambuf_iterator<char>(dofs), {}, '\n'), 126);
}

TEST_F(CliTest, ModalImportOfTheThesisTableGivesItsFrequenciesAndRows) {
  // Oracle: examples/cantilever/cantilever_modes.csv itself (thesis Table J.1 / Appendix K):
  // mode 1 has ω = 51.2249939 rad/s, tip row 2.26, actuator row 1.19.
  const CliResult run =
      quell("modal import '" + example("cantilever/cantilever_modes.csv").string() +
            "' --dofs tip:uy=tip_disp,actuator:rz=rot_L6 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto result = nlohmann::json::parse(run.out);
  ASSERT_EQ(result["frequencies_hz"].size(), 20u);
  EXPECT_NEAR(result["frequencies_hz"][0].get<double>(), 51.2249939 / (2 * M_PI), 1e-12);
  EXPECT_EQ(result["modes"][0]["rows"]["tip:uy"].get<double>(), 2.26);
  EXPECT_EQ(result["modes"][0]["rows"]["actuator:rz"].get<double>(), 1.19);
  EXPECT_EQ(result["modes"][0]["kind"], "unclassified");
}

// Every bad input: exit code 2, one line on stderr naming the problem, no output file.
struct BadInput {
  const char* name;
  const char* file;     // written to the test directory as `in.json` / `in.csv` ... (or "")
  const char* content;  // its content
  const char* args;     // the quell arguments
  const char* message;  // a part of the expected message
};

// gtest prints a parameter with this (instead of its bytes).
void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.name; }

class CliBadInputTest : public CliTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(CliBadInputTest, ExitsWithCode2AndAMessageAndNoOutputFile) {
  const BadInput& bad = GetParam();
  if (*bad.file) file(bad.file, bad.content);
  file("mode.json", kMode);
  const CliResult run = quell(bad.args);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr(bad.message));
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "out.mat"));
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(HasSubstr(".tmp")));
}

INSTANTIATE_TEST_SUITE_P(
    Cli, CliBadInputTest,
    ::testing::Values(
        BadInput{"missing_file", "", "", "info nowhere.json", "nowhere.json"},
        BadInput{"wrong_extension", "sys.txt", "A = 1", "info sys.txt", "sys.txt"},
        BadInput{"missing_variable", "in.json", R"({"A": [[1]], "C": [[1]]})", "poles in.json",
                 "'B'"},
        BadInput{"dimension_mismatch", "in.json",
                 R"({"A": [[0, 1], [-1, 0]], "B": [[1], [2], [3]], "C": [[1, 0]]})",
                 "poles in.json", "B"},
        BadInput{"non_square_a", "in.json", R"({"A": [[0, 1, 2], [-1, 0, 3]], "B": [1, 2],
                 "C": [1, 0]})",
                 "poles in.json", "square"},
        BadInput{"nan_entry", "in.json",
                 R"({"A": [[0, 1], [-1, "nan"]], "B": [0, 1], "C": [1, 0]})", "poles in.json",
                 "A(2,2)"},
        BadInput{"inf_entry", "in.json",
                 R"({"A": [[0, 1], [-1, 0]], "B": [0, "inf"], "C": [1, 0]})", "poles in.json",
                 "B(2,1)"},
        BadInput{"json_syntax", "in.json", "{\"A\": [[0, 1],\n [-1, 0]\n", "poles in.json",
                 "in.json:"},
        BadInput{"empty_csv", "in.csv", "", "sim mode.json --input in.csv -o out.csv", "in.csv"},
        BadInput{"header_only_csv", "in.csv", "t,u1\n", "sim mode.json --input in.csv -o out.csv",
                 "in.csv"},
        BadInput{"truncated_csv", "in.csv", "t,u1\n0,1\n0.1\n",
                 "sim mode.json --input in.csv -o out.csv", "in.csv:3"},
        BadInput{"wrong_input_count", "in.csv", "t,u1,u2\n0,1,2\n0.1,1,2\n",
                 "sim mode.json --input in.csv -o out.csv", "1 inputs"},
        BadInput{"no_stabilizing_riccati", "in.json",
                 R"({"A": [[1, 0], [0, 2]], "B": [1, 0], "Q": [[1, 0], [0, 1]], "R": 1})",
                 "care in.json --json", "stabiliz"},
        BadInput{"unknown_option", "", "", "norm mode.json --hinf --bogus", "--bogus"},
        BadInput{"missing_argument", "", "", "c2d mode.json --ts 0.1", "--output"},
        BadInput{"structure_syntax", "in.yaml", "links: {beam: [1, 2\n", "modal in.yaml",
                 "in.yaml:"},
        BadInput{"structure_unknown_material", "in.yaml",
                 "dimension: 2d\nmaterials:\n  steel: {E: 2.0e11, rho: 7850}\nsections:\n"
                 "  bar: {shape: rectangle, width: 0.01, height: 0.01}\nnodes:\n  a: [0, 0]\n"
                 "  b: [1, 0]\nlinks:\n  beam: {from: a, to: b, material: steal, section: bar}\n"
                 "supports:\n  a: fixed\n",
                 "modal in.yaml", "did you mean 'steel'"},
        BadInput{"import_unknown_column", "in.csv", "mode,omega_rad_s,a\n1,10,0.5\n",
                 "modal import in.csv --dofs tip:uy=b", "'b'"},
        BadInput{"unwritable_output", "", "", "bode mode.json -o no/such/dir/out.csv",
                 "no/such/dir"}),
    [](const auto& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace quell
