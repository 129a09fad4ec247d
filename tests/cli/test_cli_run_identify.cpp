// CLI tests of the identify: stage of `quell run` (issue 22). Oracle, a second path: results.json
// "identify" holds the numbers `quell ident --json` and `quell modes --json` print for the same
// record (the record: `quell sim` of the thesis cantilever's first three modes from `quell ss`,
// seeded white noise from `quell excite --seed 3`), and bad input is one error line with exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "csv_rows.hpp"

namespace quell {
namespace {

const std::string kModes = "'" + kSource + "/examples/cantilever/cantilever_modes.csv'";

// The damp()-based modes of quell ident and the stage's modal_parameters: one eigenvalue
// computation apart, to rounding.
constexpr double kSameMode = 1e-12;

// The fitted parameters of a `quell update ... --json` run; empty, with a failure, if it failed.
nlohmann::json fitted_parameters(const CliResult& update) {
  EXPECT_EQ(update.status, 0) << update.err;
  const nlohmann::json fitted = nlohmann::json::parse(update.out, nullptr, false);
  const bool has = fitted.is_object() && fitted.contains("parameters");
  EXPECT_TRUE(has) << update.out;
  return has ? fitted["parameters"] : nlohmann::json::array();
}

class RunIdentifyTest : public CliTest {
 protected:
  // data.csv: t, u, y, r; case.yaml: the cantilever's modal table with the identify: stage.
  void SetUp() override {
    CliTest::SetUp();
    ASSERT_EQ(quell("ss " + kModes +
                    " --inputs u=rot_L6 --outputs y=tip_disp r=rot_L6 --modes 3 --zeta 0.02 "
                    "-o plant.json")
                  .status,
              0);
    ASSERT_EQ(quell("excite white --fs 500 --duration 8 --seed 3 -o white.csv").status, 0);
    const CliResult merged = shell_command(
        "{ echo t,u; tail -n +2 white.csv; } > u.csv && " QUELL_EXE
        " sim plant.json --input u.csv -o y.csv && cut -d, -f2- y.csv | paste -d, u.csv - > "
        "data.csv");
    ASSERT_EQ(merged.status, 0) << merged.err;
  }

  void write_case(const std::string& identify) const {
    file("case.yaml", "model:\n  source: " + kModes +
                          "\n  modes: 3\n  zeta: 0.02\n  inputs: [u=rot_L6]\n  outputs: "
                          "[y=tip_disp, r=rot_L6]\n" +
                          identify);
  }

  nlohmann::json json_of(const CliResult& run) const {
    EXPECT_EQ(run.status, 0) << run.err;
    return nlohmann::json::parse(run.out);
  }
};

TEST_F(RunIdentifyTest, ResultsJsonHoldsTheNumbersOfIdentAndModes) {
  write_case(
      "identify:\n  data: data.csv\n  inputs: [u]\n  outputs: [y, r]\n  order: 6\n  orders: [2, "
      "12]\n");
  const CliResult run = quell("run case.yaml -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream results(dir_ / "out" / "results.json");
  const nlohmann::json stage = nlohmann::json::parse(results)["identify"];
  const nlohmann::json ident =
      json_of(quell("ident data.csv --inputs u --outputs y,r --order 6 --json"));
  const nlohmann::json modes =
      json_of(quell("modes data.csv --inputs u --outputs y,r --orders 2:12 --json"));
  EXPECT_EQ(stage["order"], ident["order"]);
  EXPECT_EQ(stage["singular_values"], ident["singular_values"]);
  EXPECT_DOUBLE_EQ(stage["Ts"].get<double>(), ident["Ts"].get<double>());
  EXPECT_EQ(stage["stabilization"], modes);
  // Every mode of the stage is a pole pair of quell ident's model (which also lists real poles).
  ASSERT_EQ(stage["modes"].size(), 3u);
  for (const auto& mode : stage["modes"]) {
    const double f = mode["frequency_hz"].get<double>();
    bool found = false;
    for (const auto& other : ident["modes"])
      if (std::abs(other["frequency_hz"].get<double>() - f) <= kSameMode * f) {
        found = true;
        EXPECT_NEAR(other["damping"].get<double>(), mode["damping"].get<double>(), kSameMode);
      }
    EXPECT_TRUE(found) << f << " Hz";
  }
  for (const char* file :
       {"report.html", "stabilization.svg", "identify_frf.svg", "identified.mat"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / file)) << file;
}

// Oracle, a second path: identify_frf.csv has a panel per input → output pair (u → y, u → r), each
// with the measured, identified and case model's |H|, and its measured curves are the H1 of
// `quell tfestimate` (MATLAB's defaults, as the stage) of the record's columns, frequency by
// frequency strictly inside (0, Nyquist).
TEST_F(RunIdentifyTest, FrequencyResponseFigureHasEveryPairAndTheirH1) {
  write_case("identify:\n  data: data.csv\n  inputs: [u]\n  outputs: [y, r]\n  order: 6\n");
  const CliResult run = quell("run case.yaml -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  const CliResult h1 = shell_command(
      "cut -d, -f1,2 data.csv > in.csv && cut -d, -f1,3,4 data.csv > out.csv && " QUELL_EXE
      " tfestimate in.csv out.csv --fs 500 -o h1.csv");
  ASSERT_EQ(h1.status, 0) << h1.err;
  std::ifstream figure(dir_ / "out" / "identify_frf.csv"), table(dir_ / "h1.csv");
  const auto text = [](std::ifstream& in) {
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const auto plotted = csv_rows(text(figure)), estimated = csv_rows(text(table));
  ASSERT_FALSE(plotted.empty());
  EXPECT_EQ(plotted.front().size(), 7u);  // f and 2 pairs × 3 curves
  for (const char* curve : {"measured", "identified model", "case model"})
    for (const char* pair : {"u → y: ", "u → r: "})
      EXPECT_TRUE(plotted.front().contains(std::string(pair) + curve)) << pair << curve;
  std::size_t compared = 0;
  for (const auto& row : estimated) {
    const double f = std::stod(row.at("f"));
    if (f <= 0.0 || f >= 250.0) continue;
    const auto at = std::find_if(plotted.begin(), plotted.end(), [&](const auto& p) {
      return std::abs(std::stod(p.at("f [Hz]")) - f) <= 1e-9 * f;
    });
    ASSERT_NE(at, plotted.end()) << f << " Hz";
    for (const char* output : {"y", "r"}) {
      const std::string name(output);
      const double h = std::hypot(std::stod(row.at(name + "_re")), std::stod(row.at(name + "_im")));
      EXPECT_NEAR(std::stod(at->at("u → " + name + ": measured")), h, 1e-9 * h) << f << " Hz";
    }
    ++compared;
  }
  EXPECT_EQ(compared, plotted.size());
}

// Runs the case and expects exit 2, one error line (stderr also has the progress lines of quell
// run) containing `message`, and no output directory.
void expect_rejected(const CliResult& run, const std::string& message, const fs::path& out) {
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
  std::size_t errors = 0;
  for (std::size_t at = run.err.find("quell: error: "); at != std::string::npos;
       at = run.err.find("quell: error: ", at + 1))
    ++errors;
  EXPECT_EQ(errors, 1u) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

// Oracle: a record of a first-order system (one real pole, `quell sim` of it) has no modes at any
// order: the stage says so (no modes, no pairs) and the report is still drawn (its stabilization
// diagram empty).
TEST_F(RunIdentifyTest, ARecordWithoutModesGivesAnEmptyDiagramAndAReport) {
  file("first.json", R"({"A": [[-5]], "B": [[5]], "C": [[1], [2]], "D": [[0], [0]]})");
  const CliResult merged =
      shell_command(QUELL_EXE
                    " sim first.json --input u.csv -o first_y.csv && cut -d, -f2- first_y.csv | "
                    "paste -d, u.csv - | sed '1s/.*/t,u,y,r/' > first.csv");
  ASSERT_EQ(merged.status, 0) << merged.err;
  write_case(
      "identify:\n  data: first.csv\n  inputs: [u]\n  outputs: [y, r]\n  order: 1\n  orders: [1, "
      "2]\n");
  const CliResult run = quell("run case.yaml -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream results(dir_ / "out" / "results.json");
  const nlohmann::json stage = nlohmann::json::parse(results)["identify"];
  EXPECT_EQ(stage["order"], 1);
  EXPECT_TRUE(stage["modes"].empty());
  EXPECT_TRUE(stage["pairs"].empty());
  EXPECT_TRUE(stage["stabilization"]["selected"].empty());
  EXPECT_TRUE(fs::exists(dir_ / "out" / "stabilization.svg"));
}

// Oracle, a second path: method vf on the H1 table of the record (`quell tfestimate`) gives the
// modes `quell fitfrf --fs --json` gives for the same table and order.
TEST_F(RunIdentifyTest, VectorFittingStageHoldsTheNumbersOfFitfrf) {
  const CliResult table = shell_command(
      "cut -d, -f1,2 data.csv > in.csv && cut -d, -f1,3,4 data.csv > out.csv && " QUELL_EXE
      " tfestimate in.csv out.csv --fs 500 --nperseg 1000 -o frf.csv");
  ASSERT_EQ(table.status, 0) << table.err;
  write_case("identify:\n  method: vf\n  frf: frf.csv\n  fs: 500\n  outputs: [y, r]\n  order: 6\n");
  const CliResult run = quell("run case.yaml -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream results(dir_ / "out" / "results.json");
  const nlohmann::json stage = nlohmann::json::parse(results)["identify"];
  EXPECT_EQ(stage["method"], "vf");
  EXPECT_TRUE(stage["stabilization"]["orders"].empty());
  const nlohmann::json fit =
      json_of(quell("fitfrf frf.csv --order 6 --fs 500 --outputs y,r --json"));
  ASSERT_EQ(stage["modes"].size(), fit["modes"].size());
  for (std::size_t k = 0; k < fit["modes"].size(); ++k) {
    const double f = fit["modes"][k]["frequency_hz"].get<double>();
    EXPECT_NEAR(stage["modes"][k]["frequency_hz"].get<double>(), f, kSameMode * f) << k;
    EXPECT_NEAR(stage["modes"][k]["damping"].get<double>(),
                fit["modes"][k]["damping"].get<double>(), kSameMode)
        << k;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out" / "stabilization.svg"));
}

// Oracle, a second path: method era on a free decay (`quell initial` of the plant) gives the
// singular values, order and stabilization diagram `quell era --free-decay --json` gives for the
// same record.
TEST_F(RunIdentifyTest, EraStageHoldsTheNumbersOfEra) {
  const CliResult decay =
      shell_command(QUELL_EXE " c2d plant.json --ts 0.002 -o plant_d.json && " QUELL_EXE
                              " initial plant_d.json --x0 1,0,1,0,1,0 --tfinal 0.6 -o decay.csv");
  ASSERT_EQ(decay.status, 0) << decay.err;
  write_case(
      "identify:\n  method: era\n  data: decay.csv\n  outputs: [y, r]\n  free_decay: true\n  "
      "order: 6\n");
  const CliResult run = quell("run case.yaml -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream results(dir_ / "out" / "results.json");
  const nlohmann::json stage = nlohmann::json::parse(results)["identify"];
  const nlohmann::json era = json_of(quell("era decay.csv --free-decay --order 6 --json"));
  EXPECT_EQ(stage["method"], "era");
  EXPECT_EQ(stage["order"], era["order"]);
  EXPECT_EQ(stage["singular_values"], era["singular_values"]);
  EXPECT_EQ(stage["modes"].size(), 3u);
  // The stabilization diagram over the default orders 2..20 is `quell era --orders 2:20`'s, and of
  // the noise-free decay it selects the plant's three modes, each at its ζ = 0.02.
  EXPECT_EQ(stage["stabilization"],
            json_of(quell("era decay.csv --free-decay --orders 2:20 --json")));
  ASSERT_EQ(stage["stabilization"]["selected"].size(), 3u);
  for (const auto& mode : stage["stabilization"]["selected"])
    EXPECT_NEAR(mode["damping"].get<double>(), 0.02, 1e-8) << mode["frequency_hz"];
  EXPECT_TRUE(fs::exists(dir_ / "out" / "stabilization.svg"));
}

TEST_F(RunIdentifyTest, BadInputIsOneErrorLineAndExitTwo) {
  write_case(
      "identify:\n  data: data.csv\n  inputs: [u]\n  outputs: [y, nope]\n  "
      "model_outputs: [y, r]\n");
  expect_rejected(quell("run case.yaml -o out1"),
                  "identify.outputs names 'nope', which is not a column", dir_ / "out1");
  write_case("identify:\n  data: data.csv\n  inputs: [u]\n  outputs: [y, r]\n  order: 900\n");
  expect_rejected(quell("run case.yaml -o out2"), "order 900 is larger than the data allow",
                  dir_ / "out2");
}

// The worked example (examples/identification/README.md). Oracle: the true arm that made the
// record (rig_true.yaml, `quell modal`): N4SID of the 148 Hz, 10-bit, 2 mV record finds its four
// modes below 74 Hz — the two lowest to 0.05 % (far above the noise and quantization), the next
// two to 0.5 % (the 115.6 Hz mode aliases to 32.4 Hz; the README measures 0.05 %) with ζ within
// 20 % of 0.01 — and `quell update` of the nominal rig.yaml from update_targets.yaml recovers the
// true E (2.06e11 Pa) to 1 % and the 15 g tip mass to 10 %.
TEST_F(CliTest, IdentificationExampleFindsTheTrueArmAndUpdatesTheModel) {
  const std::string example = kSource + "/examples/identification";
  const CliResult run = quell("run '" + example + "/case.yaml' -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream results(dir_ / "out" / "results.json");
  const nlohmann::json stage = nlohmann::json::parse(results)["identify"];
  const CliResult modal = quell("modal '" + example + "/rig_true.yaml' --modes 4 --json");
  ASSERT_EQ(modal.status, 0) << modal.err;
  const nlohmann::json truth = nlohmann::json::parse(modal.out)["frequencies_hz"];
  ASSERT_EQ(stage["modes"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const double f = truth[k].get<double>();
    EXPECT_NEAR(stage["modes"][k]["frequency_hz"].get<double>(), f, (k < 2 ? 5e-4 : 5e-3) * f) << k;
    EXPECT_NEAR(stage["modes"][k]["damping"].get<double>(), 0.01, 0.002) << k;
    EXPECT_GT(stage["pairs"][k]["mac"].get<double>(), 0.99) << k;
  }
  const nlohmann::json p = fitted_parameters(
      quell("update '" + example +
            "/rig.yaml' --targets out/update_targets.yaml --parameters "
            "'materials.steel.E[1.5e11:2.5e11],masses[1].mass[0:0.1]' -o updated.yaml --json"));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0]["fitted"].get<double>(), 2.06e11, 0.01 * 2.06e11);
  EXPECT_NEAR(p[1]["fitted"].get<double>(), 0.015, 0.1 * 0.015);
}

// The 5-DOF arm's lab test (examples/five_dof_arm/identification/README.md). Oracle: the true arm
// that made the record (arm_true.yaml, `quell modal`: its modes that move the end effector
// vertically). N4SID of the 148 Hz, 10-bit, 2 mV record at order 10 finds the five below 74 Hz —
// the first four to 0.1 % with ζ within 10 % of 0.01 (the README measures 0.05 %), the vertical
// ball-screw mode at 62.2 Hz, 12 Hz below Nyquist, to 1 % (measured 0.47 %) — each paired with
// the nominal arm's mode of its kind (quell modal numbers 2, 4, 5, 7, 9) at MAC > 0.95, and
// `quell update` of the nominal ../arm.yaml from update_targets.yaml recovers the true aluminium
// E (6.9e10 Pa) to 0.5 % and the end-effector mass (0.4083 kg) to 1 % (measured 0.15 %, 0.22 %).
TEST_F(CliTest, ArmIdentificationExampleFindsTheTrueArmAndUpdatesTheModel) {
  const std::string example = kSource + "/examples/five_dof_arm/identification";
  const CliResult run = quell("run '" + example + "/case.yaml' -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream results(dir_ / "out" / "results.json");
  const nlohmann::json stage = nlohmann::json::parse(results)["identify"];
  const CliResult modal = quell("modal '" + example + "/arm_true.yaml' --modes 10 --json");
  ASSERT_EQ(modal.status, 0) << modal.err;
  const nlohmann::json true_modes = nlohmann::json::parse(modal.out)["modes"];
  std::vector<double> truth;
  for (const auto& mode : true_modes)
    if (mode["kind"] != "lateral" && std::abs(mode["rows"]["ee:uz"].get<double>()) > 1e-6)
      truth.push_back(mode["f_hz"].get<double>());
  ASSERT_EQ(truth.size(), 5u);
  ASSERT_EQ(stage["modes"].size(), 5u);
  const int model_modes[] = {2, 4, 5, 7, 9};
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(stage["modes"][k]["frequency_hz"].get<double>(), truth[k],
                (k < 4 ? 1e-3 : 1e-2) * truth[k])
        << k;
    if (k < 4) {
      EXPECT_NEAR(stage["modes"][k]["damping"].get<double>(), 0.01, 0.001) << k;
    }
    EXPECT_EQ(stage["pairs"][k]["model_mode"], model_modes[k]) << k;
    EXPECT_GT(stage["pairs"][k]["mac"].get<double>(), 0.95) << k;
  }
  const nlohmann::json p = fitted_parameters(
      quell("update '" + kSource +
            "/examples/five_dof_arm/arm.yaml' --targets out/update_targets.yaml --parameters "
            "'materials.aluminium.E[5e10:9e10],masses[4].mass[0:1]' -o updated.yaml --json"));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0]["fitted"].get<double>(), 6.9e10, 0.005 * 6.9e10);
  EXPECT_NEAR(p[1]["fitted"].get<double>(), 0.4083, 0.01 * 0.4083);
}

// Oracle, a second path: `quell ident --sensor-chain` on the example's record of counts gives
// the singular values and order of the stage's `identify.sensor` (results.json); `quell sensor
// --record` through a noise-free chain gives, sample by sample, the counts `quell sensor
// --displacement` gives for that sample; counts the chain cannot give are one line, exit 2.
TEST_F(CliTest, SensorChainOptionsMatchTheStageAndTheSingleReading) {
  const std::string example = kSource + "/examples/identification";
  ASSERT_EQ(quell("run '" + example + "/case.yaml' -o out").status, 0);
  std::ifstream results(dir_ / "out" / "results.json");
  const nlohmann::json stage = nlohmann::json::parse(results)["identify"];
  const CliResult ident = quell("ident '" + example + "/lab_148hz.csv' --inputs a --outputs " +
                                "tip,hinge --sensor-chain '" + example +
                                "/chain_148hz.yaml' --detrend mean --order 8 --json");
  ASSERT_EQ(ident.status, 0) << ident.err;
  const nlohmann::json direct = nlohmann::json::parse(ident.out);
  EXPECT_EQ(direct["order"], stage["order"]);
  EXPECT_EQ(direct["singular_values"], stage["singular_values"]);

  const CliResult quiet = shell_command("sed 's/^  noise_v: .*/  noise_v: 0/' '" + kSource +
                                        "/examples/sensors/bk4370_arduino.yaml' > quiet.yaml");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  // Three samples on the chain's 148 Hz grid (1/148 and 2/148 s to the last digit), so that
  // measure's samples are the record's own.
  file("arm.csv",
       "t,a,y\n0,1,0.0012\n0.006756756756756757,2,-0.0031\n0.013513513513513514,3,0.00049\n");
  ASSERT_EQ(quell("sensor quiet.yaml --record arm.csv --column y -o counts.csv").status, 0);
  std::ifstream counts(dir_ / "counts.csv");
  std::string header;
  std::getline(counts, header);
  EXPECT_EQ(header, "t,a,y");
  for (const char* d : {"0.0012", "-0.0031", "0.00049"}) {
    const CliResult one = quell(std::string("sensor quiet.yaml --displacement ") + d + " --json");
    ASSERT_EQ(one.status, 0) << one.err;
    std::string row;
    ASSERT_TRUE(std::getline(counts, row)) << d;
    const std::string count = row.substr(row.rfind(',') + 1);
    EXPECT_EQ(std::stod(count), nlohmann::json::parse(one.out)["counts"].get<double>()) << d;
  }
  const CliResult bad =
      quell("ident arm.csv --inputs a --outputs y --sensor-chain quiet.yaml --order 1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("arm.csv: --sensor-chain quiet.yaml: column 'y', sample 1: expected ADC "
                         "counts 0..1023, found 0.0012"),
            std::string::npos)
      << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

}  // namespace
}  // namespace quell
