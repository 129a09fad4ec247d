// CLI tests of `quell ident` (issue 22's contract: named columns of one record). Oracle: `quell
// poles` of the model whose `quell sim` record is identified, noise-free: the same poles; and
// the messages of bad input, each one line with exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <complex>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace quell {
namespace {

// Two discrete modes, z ≈ 0.99·e^{±0.1i} and 0.95·e^{±0.5i}, at Ts = 0.01 s, two inputs and two
// outputs.
constexpr const char* kTwoModesMimo = R"({
  "A": [[0.98500832, 0.09883386, 0, 0], [-0.09883386, 0.98500832, 0, 0],
        [0, 0, 0.83368734, 0.45545284], [0, 0, -0.45545284, 0.83368734]],
  "B": [[0, 1], [1, 0], [0, 1], [1, 1]], "C": [[1, 0, 0.5, 0], [0, 1, 0, 1]],
  "D": [[0, 0], [0, 0]], "Ts": 0.01})";

// The poles of `quell poles --json`, sorted by imaginary then real part.
std::vector<std::complex<double>> sorted_poles(const CliResult& run) {
  std::vector<std::complex<double>> poles;
  const auto parsed = nlohmann::json::parse(run.out);
  for (const auto& p : parsed["poles"]) poles.emplace_back(p[0].get<double>(), p[1].get<double>());
  std::sort(poles.begin(), poles.end(), [](auto a, auto b) {
    return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real();
  });
  return poles;
}

class IdentTest : public CliTest {
 protected:
  // data.csv: t, u1, u2 (seeded white noise from `quell excite`), then y1, y2 (`quell sim`).
  void SetUp() override {
    CliTest::SetUp();
    file("model.json", kTwoModesMimo);
    ASSERT_EQ(quell("excite white --fs 100 --duration 10 --seed 1 -o u1.csv").status, 0);
    ASSERT_EQ(quell("excite white --fs 100 --duration 10 --seed 2 -o u2.csv").status, 0);
    const CliResult merged = shell_command(
        "{ echo t,u1,u2; paste -d, u1.csv u2.csv | cut -d, -f1,2,4 | tail -n +2; }"
        " > u.csv && " QUELL_EXE
        " sim model.json --input u.csv -o y.csv && cut -d, -f2- y.csv |"
        " paste -d, u.csv - > data.csv");
    ASSERT_EQ(merged.status, 0) << merged.err;
  }
};

TEST_F(IdentTest, IdentifiedModelHasThePolesOfTheSimulatedModel) {
  const CliResult truth = quell("poles model.json --json");
  ASSERT_EQ(truth.status, 0) << truth.err;
  const auto exact = sorted_poles(truth);
  ASSERT_EQ(exact.size(), 4u);
  for (const char* method : {"n4sid", "moesp"})
    for (const char* order : {"4", "auto"}) {
      SCOPED_TRACE(std::string(method) + " --order " + order);
      const CliResult run =
          quell(std::string("ident data.csv --inputs u1,u2 --outputs y1,y2 ") + "--order " + order +
                " --method " + method + " -o found.json --json");
      ASSERT_EQ(run.status, 0) << run.err;
      EXPECT_EQ(nlohmann::json::parse(run.out)["order"], 4);
      std::ifstream model(dir_ / "found.json");
      EXPECT_DOUBLE_EQ(nlohmann::json::parse(model)["Ts"].get<double>(), 0.01);
      const CliResult poles = quell("poles found.json --json");
      ASSERT_EQ(poles.status, 0) << poles.err;
      const auto found = sorted_poles(poles);
      ASSERT_EQ(found.size(), exact.size());
      constexpr double kNoiseFreeTol = 1e-8;  // issue 22: noise-free records, 1e-8 relative
      for (std::size_t k = 0; k < exact.size(); ++k)
        EXPECT_LT(std::abs(found[k] - exact[k]), kNoiseFreeTol * std::abs(exact[k])) << k;
    }
}

// One line on stderr, exit 2, with `expected` in it.
void expect_refused(const CliResult& run, const std::string& expected) {
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST_F(IdentTest, RefusesAColumnTheRecordDoesNotHave) {
  expect_refused(quell("ident data.csv --inputs u1,u3 --outputs y1 --order 4"),
                 "data.csv: --inputs names 'u3', which is not a column (the columns are: t, u1, "
                 "u2, y1, y2)");
  expect_refused(quell("ident data.csv --inputs u1 --outputs y7 --order 4"),
                 "--outputs names 'y7'");
}

TEST_F(IdentTest, RefusesNanSamplesWithTheReadersMessage) {
  file("nan.csv", "t,u1,y1\n0,1,0\n0.01,nan,1\n0.02,1,0\n");
  expect_refused(quell("ident nan.csv --inputs u1 --outputs y1"),
                 "nan.csv:3: column 'u1': 'nan' is not a finite number");
}

TEST_F(IdentTest, RefusesAConstantInputAsNotPersistentlyExciting) {
  ASSERT_EQ(shell_command("{ echo t,u1,u2,y1,y2; tail -n +2 data.csv | cut -d, -f1,2 |"
                          " sed 's/$/,3,0,0/'; } > dc.csv")
                .status,
            0);
  expect_refused(quell("ident dc.csv --inputs u1,u2 --outputs y1,y2 --order 4"),
                 "n4sid: input 2 is constant (3) over the 1001 samples: it is not persistently "
                 "exciting");
}

TEST_F(IdentTest, RefusesAnOrderLargerThanTheDataAllow) {
  // 1001 samples of 2 inputs and 2 outputs: (1001 + 1)/(2·5) = 100 block rows, 99 states.
  expect_refused(quell("ident data.csv --inputs u1,u2 --outputs y1,y2 --order 100"),
                 "n4sid: order 100 is larger than the data allow: 1001 samples of 2 inputs and 2 "
                 "outputs give at most 100 block rows, so at most 99 states (an order n needs "
                 "1009 samples)");
  expect_refused(quell("ident data.csv --inputs u1 --outputs y1 --order four"),
                 "--order: expected a positive number of states or auto, got 'four'");
}

// Three continuous modes (3, 7.5 and 13 Hz; ζ = 0.02, 0.015, 0.03), one input, three sensors,
// x = [q; q̇]; `quell sim` samples it by zero-order hold at the record's step.
std::string three_modes_json() {
  const std::array<double, 3> hz{3.0, 7.5, 13.0}, zeta{0.02, 0.015, 0.03};
  nlohmann::json A = nlohmann::json::array();
  for (int r = 0; r < 6; ++r) {
    std::vector<double> row(6, 0.0);
    if (r < 3)
      row[std::size_t(r + 3)] = 1.0;
    else {
      const double w = 2 * std::numbers::pi * hz[std::size_t(r - 3)];
      row[std::size_t(r - 3)] = -w * w;
      row[std::size_t(r)] = -2 * zeta[std::size_t(r - 3)] * w;
    }
    A.push_back(row);
  }
  const nlohmann::json B = {{0}, {0}, {0}, {1}, {0.7}, {-0.4}};
  const nlohmann::json C = {
      {1, 0.5, 0.2, 0, 0, 0}, {0.3, -1, 0.6, 0, 0, 0}, {-0.5, 0.4, 1, 0, 0, 0}};
  return nlohmann::json{{"A", A}, {"B", B}, {"C", C}, {"D", {{0}, {0}, {0}}}}.dump();
}

// Oracle: `quell damp` of the continuous model whose `quell sim` record is analyzed: the three
// selected modes have its frequencies and damping ratios to 1e-6. A noise-free record leaves the
// orders above 6 without information (SLICOT fits rounding), so the outputs get a seeded uniform
// noise floor of ±1e-9 (about 1e-6 of their RMS, ~1e-3).
TEST_F(CliTest, ModesSelectsTheModesOfTheSimulatedModel) {
  file("three.json", three_modes_json());
  ASSERT_EQ(quell("excite white --fs 200 --duration 20 --seed 3 -o u.csv").status, 0);
  const CliResult merged =
      shell_command(QUELL_EXE
                    " sim three.json --input u.csv -o y.csv && cut "
                    "-d, -f2- y.csv | paste -d, u.csv - | awk -F, -v OFS=, -v OFMT=%.17g -v "
                    "CONVFMT=%.17g 'BEGIN { srand(5) } NR > 1 { "
                    "for (i = 3; i <= 5; ++i) $i += 2e-9 * "
                    "(rand() - 0.5) } 1' > data.csv");
  ASSERT_EQ(merged.status, 0) << merged.err;
  const CliResult run = quell("modes data.csv --inputs u --outputs y1,y2,y3 --orders 2:16 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto found = nlohmann::json::parse(run.out);
  EXPECT_EQ(found["orders"].size(), 15u);
  const auto exact = nlohmann::json::parse(quell("damp three.json --json").out)["poles"];
  ASSERT_EQ(found["selected"].size(), 3u);
  constexpr double kNoiseFreeTol = 1e-6;  // issue 22
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& mode = found["selected"][k];
    const double w = exact[2 * k]["frequency"].get<double>();
    const double zeta = exact[2 * k]["damping"].get<double>();
    EXPECT_NEAR(mode["frequency"].get<double>(), w, kNoiseFreeTol * w);
    EXPECT_NEAR(mode["damping"].get<double>(), zeta, kNoiseFreeTol * zeta);
    EXPECT_EQ(mode["shape"].size(), 3u);
  }
}

// Several records are experiments of one model. Oracle: the poles of the simulated model, from
// the two halves of its record given as two files.
TEST_F(IdentTest, TwoHalvesOfTheRecordAsTwoExperimentsGiveThePoles) {
  ASSERT_EQ(shell_command("head -n 501 data.csv > a.csv && { head -n 1 data.csv; tail -n 500 "
                          "data.csv; } > b.csv")
                .status,
            0);
  const auto exact = sorted_poles(quell("poles model.json --json"));
  for (const char* command : {"ident a.csv b.csv --inputs u1,u2 --outputs y1,y2 --order 4 "
                              "-o found.json --json",
                              "modes a.csv b.csv --inputs u1,u2 --outputs y1,y2 --orders 2:6"}) {
    const CliResult run = quell(command);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.err, "");
  }
  const auto found = sorted_poles(quell("poles found.json --json"));
  ASSERT_EQ(found.size(), exact.size());
  for (std::size_t k = 0; k < exact.size(); ++k)
    EXPECT_LT(std::abs(found[k] - exact[k]), 1e-8 * std::abs(exact[k])) << k;
  ASSERT_EQ(shell_command("awk -F, -v OFS=, 'NR > 1 { $1 = $1 * 2 } 1' b.csv > slow.csv").status,
            0);
  expect_refused(quell("ident a.csv slow.csv --inputs u1,u2 --outputs y1,y2 --order 4"),
                 "the experiments must share one");
}

// Oracle: an invariant — an offset added to the columns is what --detrend mean removes, so the
// model is that of the record without it.
TEST_F(IdentTest, DetrendRemovesAnOffsetExactly) {
  ASSERT_EQ(shell_command("awk -F, -v OFS=, -v OFMT=%.17g -v CONVFMT=%.17g 'NR > 1 { $2 += 5; "
                          "$4 -= 3 } 1' data.csv > offset.csv")
                .status,
            0);
  const std::string ident = " --inputs u1,u2 --outputs y1,y2 --order 4 --detrend mean -o ";
  ASSERT_EQ(quell("ident data.csv" + ident + "plain.json").status, 0);
  ASSERT_EQ(quell("ident offset.csv" + ident + "offset.json").status, 0);
  const auto plain = sorted_poles(quell("poles plain.json --json"));
  const auto offset = sorted_poles(quell("poles offset.json --json"));
  ASSERT_EQ(plain.size(), 4u);
  ASSERT_EQ(offset.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT(std::abs(plain[k] - offset[k]), 1e-9) << k;
}

// Oracle: the modes of a record decimated by R are the system's, z → z^R (the anti-alias filter
// acts on input and output alike). fir1(30, 1/R) is −6 dB at the new Nyquist frequency, so the
// white input's band edge aliases and the 4-state model is close, not exact: measured 3.8e-3
// (the pair at 1 rad/sample after decimation).
TEST_F(IdentTest, DecimatedRecordHasThePolesToThePowerR) {
  const CliResult run = quell(
      "ident data.csv --inputs u1,u2 --outputs y1,y2 --order 4 --decimate 2 -o half.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(run.out)["Ts"].get<double>(), 0.02);
  std::vector<std::complex<double>> squared;
  for (const auto& z : sorted_poles(quell("poles model.json --json"))) squared.push_back(z * z);
  std::sort(squared.begin(), squared.end(), [](auto a, auto b) {
    return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real();
  });
  const auto found = sorted_poles(quell("poles half.json --json"));
  ASSERT_EQ(found.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT(std::abs(found[k] - squared[k]), 1e-2) << k;
}

TEST_F(IdentTest, ResampleMakesJitteryTimestampsUniform) {
  // The same samples with t moved by up to ±2e-4 s (2 % of a step): not uniform.
  ASSERT_EQ(shell_command("awk -F, -v OFS=, -v OFMT=%.17g -v CONVFMT=%.17g 'NR > 2 { $1 += "
                          "2e-4 * ((NR * 7919) % 11 - 5) / 5 } 1' data.csv > jitter.csv")
                .status,
            0);
  expect_refused(quell("ident jitter.csv --inputs u1,u2 --outputs y1,y2 --order 4"),
                 "jitter.csv: expected uniform samples");
  const CliResult run =
      quell("ident jitter.csv --inputs u1,u2 --outputs y1,y2 --order 4 --resample 100 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(run.out)["Ts"].get<double>(), 0.01);
}

TEST_F(IdentTest, WarnsAboutClippedSamplesAndOutliers) {
  // y1 held at 0.5 wherever it exceeds it (a sensor at its rail), y2 with one spike.
  ASSERT_EQ(shell_command("awk -F, -v OFS=, -v OFMT=%.17g -v CONVFMT=%.17g 'NR > 1 { if ($4 > "
                          "0.5) $4 = 0.5 } NR == 601 { $5 += 1e3 } 1' data.csv > bad.csv")
                .status,
            0);
  const CliResult run = quell("ident bad.csv --inputs u1,u2 --outputs y1,y2 --order 4");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("quell: warning: bad.csv: column 'y1' sits at its extreme value 0.5 for "
                         "samples "),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("quell: warning: bad.csv: column 'y2' has 1 outlier(s), more than 6 "
                         "scales (1.4826 MAD) from the median of its block of 101 samples: "
                         "sample 600"),
            std::string::npos)
      << run.err;
}

// quell fitfrf of quell tfestimate's table. Oracle: `quell damp` of the continuous model whose
// record was estimated; the discrete fit (--fs) of the band to 40 Hz in relative error has its
// modes within the H1 estimate's leakage bias (as in tests/identification: τ/T of a few %).
TEST_F(CliTest, FitfrfOfATfestimateTableGivesTheModes) {
  file("three.json", three_modes_json());
  ASSERT_EQ(quell("excite white --fs 200 --duration 600 --seed 3 -o u.csv").status, 0);
  ASSERT_EQ(quell("sim three.json --input u.csv -o y.csv").status, 0);
  ASSERT_EQ(quell("tfestimate u.csv y.csv --fs 200 --nperseg 8192 -o frf.csv").status, 0);
  const CliResult run =
      quell("fitfrf frf.csv --order 6 --fs 200 --fmax 40 --weight relative -o fit.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto found = nlohmann::json::parse(run.out);
  EXPECT_TRUE(found["converged"].get<bool>());
  const auto exact = nlohmann::json::parse(quell("damp three.json --json").out)["poles"];
  ASSERT_EQ(found["modes"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const double f = exact[2 * k]["frequency"].get<double>() / (2 * std::numbers::pi);
    const double zeta = exact[2 * k]["damping"].get<double>();
    EXPECT_NEAR(found["modes"][k]["frequency_hz"].get<double>(), f, 1e-3 * f);
    EXPECT_NEAR(found["modes"][k]["damping"].get<double>(), zeta, 0.1 * zeta);
  }
  EXPECT_EQ(quell("poles fit.json").status, 0);
  const CliResult bad = quell("fitfrf u.csv --order 2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("u.csv:1: first column must be 'f', got 't'"), std::string::npos)
      << bad.err;
}

// ERA of a free decay. Oracle: `quell poles` of the model whose `quell initial` response from
// x0 is the record: y_k = C A^k x0 are the Markov parameters of (A, x0, C), noise-free.
TEST_F(IdentTest, EraOfAFreeDecayHasThePolesOfTheModel) {
  ASSERT_EQ(quell("initial model.json --x0 1,0.5,-0.3,0.8 --tfinal 3 -o decay.csv").status, 0);
  const CliResult run = quell("era decay.csv --free-decay --order 4 -o decay_model.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto exact = sorted_poles(quell("poles model.json --json"));
  const auto found = sorted_poles(quell("poles decay_model.json --json"));
  ASSERT_EQ(found.size(), exact.size());
  for (std::size_t k = 0; k < exact.size(); ++k)
    EXPECT_LT(std::abs(found[k] - exact[k]), 1e-8 * std::abs(exact[k])) << k;
}

TEST_F(CliTest, ModesRefusesOrdersThatAreNotARange) {
  file("d.csv", "t,u1,y1\n0,1,0\n0.01,2,1\n0.02,1,0\n");
  const CliResult run = quell("modes d.csv --inputs u1 --outputs y1 --orders 5:3");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--orders: expected MIN:MAX with 1 <= MIN < MAX, got '5:3'"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace quell
