// End-to-end tests of `quell run` on the example case files: the key numbers of results.json
// against the thesis's published values (Tables 3.2/3.3 frequencies, the Table 3.4–3.6 ranking,
// the chapter-4 closed loops as quell reaches them, docs/hinf-designs.md) and the acceptance
// figures of the earlier issues; the files of the report; and bad case files (exit 2,
// file:line:column: field, nothing left behind).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// The thesis prints frequencies to 4 significant digits (Tables 3.2, 3.3): a printed value f
// stands for f ± half a unit of its 4th digit (0.6 units allow for the rounding of the printed
// ω² entries from which the example data recover ω). The data come from the appendices' A
// matrices, which differ from the tables by up to 2.6e-4 relative (2L2JM mode 3: Appendix L's
// 28137 rad²/s² is 26.697 Hz, Table 3.3 prints 26.69; mode 8: 266.67 vs 266.6, and 266.7 with
// 100 elements), so the tolerance is at least 3e-4 relative.
constexpr double kTableVsAppendixRelTol = 3e-4;

double printed_frequency_tol(double f) {
  if (f == 0.0) return 1e-9;
  return std::max(0.6 * std::pow(10.0, std::floor(std::log10(f)) - 3.0),
                  kTableVsAppendixRelTol * f);
}

std::string example_case(const std::string& name) {
  return "'" + kSource + "/examples/" + name + "/case.yaml'";
}

nlohmann::json run_results(const fs::path& out) {
  std::ifstream in(out / "results.json");
  return nlohmann::json::parse(in);
}

// The normalized RMS of `model` in the comparison table.
double run_normalized_rms(const nlohmann::json& r, const std::string& model) {
  for (const auto& row : r["comparison"]["normalized_rms"])
    if (row["model"] == model) return row["normalized_rms"].get<double>();
  ADD_FAILURE() << "no model " << model;
  return 0.0;
}

// Expects the modal frequencies to start with the thesis's (Hz).
void expect_frequencies(const nlohmann::json& r, const std::vector<double>& thesis) {
  const auto f = r["model"]["frequencies_hz"].get<std::vector<double>>();
  ASSERT_GE(f.size(), thesis.size());
  for (std::size_t k = 0; k < thesis.size(); ++k)
    EXPECT_NEAR(f[k], thesis[k], printed_frequency_tol(thesis[k])) << "mode " << k + 1;
}

const nlohmann::json& run_loop(const nlohmann::json& r, const char* name) {
  return r["controller"]["loops"][name];
}

double json_double(const nlohmann::json& value) { return value.get<double>(); }

// Every figure of results.json exists as an SVG of its own and is inlined in report.html; the
// report is self-contained (no <img>, no src= and no link to the network; the SVG namespaces
// are URIs, not links).
void expect_figures(const fs::path& out, const std::vector<std::string>& expected) {
  const nlohmann::json r = run_results(out);
  std::vector<std::string> files;
  for (const auto& f : r["figures"]) files.push_back(f["file"].get<std::string>());
  for (const std::string& file : expected)
    EXPECT_NE(std::find(files.begin(), files.end(), file), files.end()) << file;
  std::ifstream html(out / "report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), {});
  std::size_t inline_svgs = 0;
  for (std::size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1))
    ++inline_svgs;
  EXPECT_EQ(inline_svgs, files.size());
  for (const std::string& file : files) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
    EXPECT_GT(fs::file_size(out / file), 1000u) << file;
  }
  EXPECT_EQ(page.find("<img"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
}

// Oracles: the thesis's Table 3.2 (FEA-A, 42 elements) for the frequencies; matched DC keeps the
// DC gain (rounding level, thesis eq. 3-46); BMDC beats the Truncated model against the Newmark
// reference and the full model is closest (the ranking of Tables 3.4–3.6; the thesis's own Table
// 3.4 has the full model worst, 1 / 0.9960 / 0.9966, which its Fig. 3.8 does not support:
// examples/cantilever/README.md); the LQG designed on the 4-state model stabilizes the full
// 40-state model and lowers the disturbance-to-tip H∞ norm by ≥ 20 dB (issue 5's cantilever
// target; tests/control/test_cantilever_lqr.cpp finds the same 27.9 dB through the library).
TEST_F(CliTest, RunCantileverCase) {
  const CliResult run = quell("run " + example_case("cantilever") + " -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("out/report.html"));
  EXPECT_THAT(run.err, HasSubstr("run: [6/6] report"));
  const nlohmann::json r = run_results(dir_ / "out");
  expect_frequencies(r, {8.153, 51.07, 142.9, 279.7, 461.7, 688.5});
  EXPECT_EQ(r["model"]["states"], 40);
  EXPECT_EQ(r["reduction"]["order"], 4);
  EXPECT_LT(json_double(r["reduction"]["dc_gain_error"]), 1e-12);
  EXPECT_LE(json_double(r["reduction"]["hinf_error"]), json_double(r["reduction"]["error_bound"]));
  EXPECT_LT(run_normalized_rms(r, "full"), run_normalized_rms(r, "reduced"));
  EXPECT_LT(run_normalized_rms(r, "reduced"), run_normalized_rms(r, "truncated"));
  EXPECT_TRUE(r["controller"]["stable_on_full"].get<bool>());
  EXPECT_TRUE(run_loop(r, "RCL")["stable"].get<bool>());
  EXPECT_NEAR(json_double(r["controller"]["reduction_db"]), 27.9, 0.1);
  EXPECT_LT(json_double(r["controller"]["peak_closed"]), json_double(r["controller"]["peak_open"]));
  for (const char* file : {"full.mat", "reduced.mat", "truncated.mat", "controller.mat",
                           "closed_loop.mat", "reference.csv", "responses.csv", "loops.csv",
                           "disturbance.csv", "psd.csv", "harmonic.csv"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / file)) << file;
  expect_figures(dir_ / "out",
                 {"mode_shapes.svg", "hsv.svg", "gramians.svg", "tip.svg", "loops.svg",
                  "efforts.svg", "loops_sigma.svg", "harmonic.svg", "random.svg", "psd.svg"});
}

// Oracles: Table 3.3 (FEA-A, 37 elements; the data carry Appendix L's printed ω₂ = 1 rad/s,
// 0.159 Hz, where the table prints 0); Table 3.5's ranking (BMDC far closer to the Newmark
// reference than the Truncated model of the same order; thesis 0.0471 / 0.2612 / 1). Section
// 4.4's H∞ design as quell reaches it (docs/hinf-designs.md): the controller from the 8-state
// BMDC model stabilizes the full 40-state plant (its closed-loop poles), the full and reduced
// closed loops respond alike (thesis: "same results"; within 5 %), the torques stay in the
// thesis's ±2 N·m, the tip H∞ is −29.8 dB on the full plant (mode 5 left alone) and −54.7 dB on
// the BMDC model (thesis −58.2 dB); sampled at 20 kHz (tustin) the loop is stable and within
// 0.01 dB of the continuous one, while the controller reduced 13 → 12 states (bound 2.5, larger
// than the loop can take) destabilizes it and the check reports it. The vibration evaluation: the
// closed loop lowers the disturbance-to-tip peak of mode 3 (26.7 Hz, Table 3.3) by ≥ 40 dB.
TEST_F(CliTest, RunTwoLinkCase) {
  const CliResult run = quell("run " + example_case("two_link") + " -o two_link");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json r = run_results(dir_ / "two_link");
  expect_frequencies(r, {0.0, 0.1592, 26.69, 46.18, 99.28, 133.5, 217.2, 266.6});
  EXPECT_LT(run_normalized_rms(r, "reduced"), 0.8 * run_normalized_rms(r, "truncated"));
  EXPECT_LT(run_normalized_rms(r, "full"), 0.1);
  const nlohmann::json& k = r["controller"];
  EXPECT_EQ(k["type"], "hinf");
  EXPECT_EQ(k["designed_on_states"], 8);
  EXPECT_EQ(k["plant_states"], 40);
  EXPECT_TRUE(run_loop(r, "FCL")["stable"].get<bool>());
  EXPECT_TRUE(run_loop(r, "RCL")["stable"].get<bool>());
  EXPECT_NEAR(json_double(run_loop(r, "FCL")["hinf_db"][0]), -29.8, 0.2);
  EXPECT_NEAR(json_double(run_loop(r, "RCL")["hinf_db"][0]), -54.7, 0.2);
  const double fcl = json_double(run_loop(r, "FCL")["peak"][0]),
               rcl = json_double(run_loop(r, "RCL")["peak"][0]);
  EXPECT_NEAR(fcl, rcl, 0.05 * rcl);
  EXPECT_LT(fcl, 0.1 * json_double(run_loop(r, "FOL")["peak"][0]));
  EXPECT_LT(json_double(run_loop(r, "FCL")["peak"][1]), 2.0);  // N·m
  EXPECT_LT(json_double(run_loop(r, "FCL")["peak"][2]), 2.0);
  EXPECT_FALSE(k["reduced_controller"]["stable"].get<bool>());
  EXPECT_GT(json_double(k["reduced_controller"]["error_bound"]), 1.0);
  EXPECT_TRUE(k["discretized"]["stable"].get<bool>());
  EXPECT_NEAR(json_double(k["discretized"]["hinf_db"]),
              json_double(run_loop(r, "FCL")["hinf_db"][0]), 0.01);
  const auto peak_near = [&](const char* side, double f_hz) {
    for (const auto& p : r["vibration"]["harmonic_peaks"][side])
      if (std::abs(json_double(p["f_hz"]) - f_hz) < 0.5) return json_double(p["db"]);
    ADD_FAILURE() << side << ": no peak near " << f_hz << " Hz";
    return 0.0;
  };
  EXPECT_GT(peak_near("open", 26.7) - peak_near("closed", 26.7), 40.0);
  // The sampled loop with the ±2 N·m actuators, the 10-bit sensor chain and one sample of
  // delay: no saturation (the continuous loop's torques are below 2 N·m) and a tip peak within
  // 5 % of the continuous loop's (measured 0.8 %: 2 kHz sampling is 20× mode 5).
  const nlohmann::json& hw = r["hardware"];
  EXPECT_FALSE(hw["diverged"].get<bool>());
  EXPECT_EQ(hw["delay_samples"], 1);
  for (const auto& a : hw["actuators"]) {
    EXPECT_TRUE(a["feasible"].get<bool>()) << a["control"];
    EXPECT_LT(json_double(a["peak_applied"]), 2.0);
  }
  EXPECT_NEAR(json_double(hw["peak"]["tip"]), fcl, 0.05 * fcl);
  expect_figures(dir_ / "two_link", {"loops.svg", "hardware_effort.svg", "hardware_output.svg"});
}

// Oracles: Table 3.6's ranking with the thesis's rigid modes 1, 2, 4 (6 rigid states); section
// 4.5's design on the tip relative to the base (the only controllable output,
// docs/hinf-designs.md): mode 1 drops out exactly (its relative-tip row is 0.11 − 0.11), the
// 10-state BMDC design stabilizes the full relative plant, whose tip H∞ is −86.7 dB (the
// library test's value; the Octave baseline −89 dB, the thesis −128 dB), the relative
// tip peak falls to less than a tenth of the open loop's, and the closed loop's RMS too.
TEST_F(CliTest, RunFiveDofCase) {
  const CliResult run = quell("run " + example_case("five_dof") + " -o five_dof");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json r = run_results(dir_ / "five_dof");
  EXPECT_EQ(r["reduction"]["rigid_states"], 6);
  EXPECT_LT(run_normalized_rms(r, "reduced"), 0.8 * run_normalized_rms(r, "truncated"));
  EXPECT_LT(run_normalized_rms(r, "full"), 0.1);
  const nlohmann::json& k = r["controller"];
  EXPECT_EQ(k["loop_outputs"][0], "tip_rel");
  EXPECT_LT(k["plant_states"].get<int>(), 60);
  EXPECT_EQ(k["designed_on_states"], 10);
  EXPECT_TRUE(run_loop(r, "FCL")["stable"].get<bool>());
  EXPECT_NEAR(json_double(run_loop(r, "FCL")["hinf_db"][0]), -86.7, 0.2);
  EXPECT_LT(json_double(run_loop(r, "FCL")["peak"][0]),
            0.1 * json_double(run_loop(r, "FOL")["peak"][0]));
  EXPECT_LT(json_double(r["vibration"]["rms_closed"]),
            0.1 * json_double(r["vibration"]["rms_open"]));
  // The MST342C02 steppers (thesis chapter 5) cannot follow this controller: the joint rates it
  // needs exceed the motor table's top speed, 10 rev/s through the 100:1 gear = 2π/10 rad/s
  // (closed form from examples/motors/mst342c02.yaml), and the loop reports it.
  for (const auto& a : r["hardware"]["actuators"]) {
    EXPECT_NEAR(json_double(a["max_rate"]), 2.0 * std::numbers::pi * 10.0 / 100.0, 1e-12);
    EXPECT_GT(json_double(a["peak_rate"]), json_double(a["max_rate"]));
    EXPECT_FALSE(a["feasible"].get<bool>());
  }
}

// Oracle: a rerun with the same case writes the same numbers (seeded disturbance and sensor
// noise).
TEST_F(CliTest, RunIsDeterministic) {
  ASSERT_EQ(quell("run " + example_case("five_dof") + " -o a").status, 0);
  ASSERT_EQ(quell("run " + example_case("five_dof") + " -o b").status, 0);
  nlohmann::json a = run_results(dir_ / "a"), b = run_results(dir_ / "b");
  EXPECT_EQ(a["controller"], b["controller"]);
  EXPECT_EQ(a["vibration"], b["vibration"]);
  EXPECT_EQ(a["hardware"], b["hardware"]);
}

// A case on the cantilever's modal table with an LQG controller and the disturbance `signal`.
std::string cantilever_case(const std::string& signal) {
  return "model:\n  source: '" + kSource +
         "/examples/cantilever/cantilever_modes.csv'\n  zeta: 0.02\n  inputs: [u=rot_L6]\n"
         "  outputs: [y=tip_disp]\ncontroller: {type: lqg, control_input: u, q_output: 1.0e7}\n"
         "disturbance:\n  input: u\n  dt: 0.001\n  duration: 0.2\n" +
         signal;
}

// The disturbance column of OUT/disturbance.csv.
std::vector<double> disturbance_column(const fs::path& out, std::vector<double>* t = nullptr) {
  std::ifstream in(out / "disturbance.csv");
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> values;
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    if (t) t->push_back(std::stod(line.substr(0, comma)));
    values.push_back(std::stod(line.substr(comma + 1)));
  }
  return values;
}

// Oracles: a sine disturbance is amplitude·sin(2πft) on the grid (closed form, to the 17
// digits the CSV keeps); a uniform one held every 10 ms is constant over each hold (10 samples
// of 1 ms) and inside ±amplitude; a CSV record is held between its samples (zero-order hold).
TEST_F(CliTest, RunDisturbanceGenerators) {
  constexpr double kSineTol = 1e-12;  // sin of the 1e-3 grid, printed with 17 digits
  file("sine.yaml", cantilever_case("  signal: sine\n  amplitude: 3\n  frequency: 7\n"));
  ASSERT_EQ(quell("run sine.yaml -o sine").status, 0);
  std::vector<double> t;
  const std::vector<double> sine = disturbance_column(dir_ / "sine", &t);
  ASSERT_EQ(sine.size(), 201u);
  for (std::size_t k = 0; k < sine.size(); ++k)
    EXPECT_NEAR(sine[k], 3.0 * std::sin(2.0 * std::numbers::pi * 7.0 * t[k]), kSineTol) << k;
  file("uniform.yaml", cantilever_case("  signal: uniform\n  amplitude: 4\n  hold: 0.01\n"));
  ASSERT_EQ(quell("run uniform.yaml -o uniform").status, 0);
  const std::vector<double> uniform = disturbance_column(dir_ / "uniform");
  for (std::size_t k = 0; k < uniform.size(); ++k) {
    EXPECT_LE(std::abs(uniform[k]), 4.0);
    if (k % 10 != 0) {
      EXPECT_EQ(uniform[k], uniform[k - 1]) << k;
    }
  }
  EXPECT_NE(uniform[0], uniform[10]);
  file("record.csv", "t,force\n0,1\n0.05,-2\n0.1,3\n0.15,-4\n0.2,5\n");
  file("record.yaml", cantilever_case("  signal: csv\n  file: record.csv\n  column: force\n"));
  ASSERT_EQ(quell("run record.yaml -o record").status, 0);
  const std::vector<double> record = disturbance_column(dir_ / "record");
  EXPECT_EQ(record[0], 1.0);
  EXPECT_EQ(record[49], 1.0);
  EXPECT_EQ(record[50], -2.0);
  EXPECT_EQ(record[199], -4.0);
  EXPECT_EQ(record[200], 5.0);
}

// Oracle: the cantilever structure (quell's FE model of Table 3.1) under base motion, the tip
// relative to the base: at the first mode the relative displacement transmissibility is
// φ₁Γ₁/(2ζ) (single-mode resonance, Rao §3.6; φ₁Γ₁ = 1.566 is the classical clamped-free tip
// participation, Blevins Table 8-1), 39.15 at ζ = 0.02, at f₁ = 8.153 Hz (Table 3.2). 1 %: the
// other modes' share at ω₁ and the 4 digits of 1.566. The LQG loop lowers that peak by ≥ 15 dB.
TEST_F(CliTest, RunBaseExcitationTransmissibility) {
  constexpr double kZeta = 0.02, kTipParticipation = 1.566;
  file("base.yaml", "model:\n  source: '" + kSource +
                        "/examples/cantilever/structure.yaml'\n  zeta: 0.02\n"
                        "  inputs: [u=actuator:rz, \"ab=base(uy):disturbance\"]\n"
                        "  outputs: [tip=tip:uy:rel]\n"
                        "controller: {type: lqg, control_input: u, q_output: 1.0e7}\n"
                        "disturbance: {input: ab, amplitude: 1, hold: 0.01, dt: 5.0e-4, "
                        "duration: 1}\nvibration: {fmin: 1, fmax: 300}\n");
  const CliResult run = quell("run base.yaml -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json v = run_results(dir_ / "out")["vibration"];
  EXPECT_EQ(v["quantity"], "relative displacement transmissibility");
  const nlohmann::json& first = v["harmonic_peaks"]["open"][0];
  EXPECT_NEAR(json_double(first["f_hz"]), 8.153, printed_frequency_tol(8.153));
  const double resonance = kTipParticipation / (2.0 * kZeta);
  EXPECT_NEAR(json_double(first["magnitude"]), resonance, 0.01 * resonance);
  // OUT/harmonic.csv: f, open dB, closed dB; the row of the open-loop peak.
  std::ifstream csv(dir_ / "out" / "harmonic.csv");
  std::string line;
  std::getline(csv, line);
  bool found = false;
  while (std::getline(csv, line)) {
    double f = 0.0, open_db = 0.0, closed_db = 0.0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &f, &open_db, &closed_db), 3) << line;
    if (f != json_double(first["f_hz"])) continue;
    found = true;
    EXPECT_LT(closed_db, open_db - 15.0);
  }
  EXPECT_TRUE(found);
}

// A minimal case on the two-link modal table, with `extra` appended.
std::string two_link_case(const std::string& extra) {
  return "model:\n  source: modes.csv\n  inputs: [tau1=hinge_rot, \"d=L6_disp:disturbance\", "
         "tau2=middle_rot]\n  outputs: [tip=tip_disp]\n" +
         extra;
}

class RunBadInput : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    fs::copy_file(kSource + "/examples/two_link/twolink_modes.csv", dir_ / "modes.csv");
  }
  // Runs the case, expects exit 2 and `message` on stderr, and that nothing but the case, the
  // modal table and the fixture's stderr.txt is left (no OUT, no temporary directory).
  void expect_rejected(const std::string& yaml, const std::string& message) {
    file("bad.yaml", yaml);
    const CliResult run = quell("run bad.yaml -o out");
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_THAT(run.err, HasSubstr(message));
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;  // one message
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 3);
  }
};

// Oracle for the next tests: the message names the file, line, column and field (the case's
// text, counted by hand), suggests the valid name, and nothing is left behind.
TEST_F(RunBadInput, TypoInAFieldName) {
  expect_rejected(
      "model:\n  source: modes.csv\n  inputs: [tau1=hinge_rot]\n  outptus: [tip=tip_disp]\n",
      "bad.yaml:4:3: model.outptus: unknown key (did you mean 'outputs'?)");
}

TEST_F(RunBadInput, TypoInAControllerField) {
  expect_rejected(two_link_case("controller:\n  type: hinf\n  controls: [tau1, tau2]\n  wieghts:\n"
                                "    performance: 1\n"),
                  "bad.yaml:8:3: controller.wieghts: unknown key (did you mean 'weights'?)");
}

TEST_F(RunBadInput, UnknownSignalName) {
  expect_rejected(two_link_case("controller:\n  type: hinf\n  controls: [tau1, torque2]\n"
                                "  weights: {performance: 1, effort: 1}\n"),
                  "bad.yaml:7:20: controller.controls: 'torque2' is not an input of the model");
}

TEST_F(RunBadInput, WrongType) {
  expect_rejected(two_link_case("reduction:\n  order: four\n"), "bad.yaml:6:10: reduction.order");
}

TEST_F(RunBadInput, WeightThatCannotBeBuilt) {
  // makeweight needs dc and hf on opposite sides of the crossover magnitude (1 here).
  expect_rejected(two_link_case("controller:\n  type: hinf\n  controls: [tau1]\n  weights:\n"
                                "    performance: 1\n    effort: {dc: 2, crossover: 10, hf: 3}\n"),
                  "bad.yaml:10:13: controller.weights.effort");
}

TEST_F(RunBadInput, MissingDisturbanceFile) {
  expect_rejected(two_link_case("disturbance:\n  input: d\n  signal: csv\n  file: nowhere.csv\n"
                                "  dt: 0.001\n  duration: 1\n"),
                  "bad.yaml:8:9: disturbance.file: no such file");
}

TEST_F(CliTest, RunRejectsAMissingModelFileAndAnUnwritableOutput) {
  file("missing.yaml", "model:\n  source: nowhere.csv\n  inputs: [a=x]\n  outputs: [y=z]\n");
  const CliResult missing = quell("run missing.yaml -o out");
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("missing.yaml:2:11: model.source: no such file"));
  const CliResult no_parent = quell("run " + example_case("two_link") + " -o no/such/dir/out");
  EXPECT_EQ(no_parent.status, 2);
  EXPECT_THAT(no_parent.err, HasSubstr("the parent directory"));
  file("plain", "not a directory\n");
  const CliResult not_a_directory = quell("run " + example_case("two_link") + " -o plain");
  EXPECT_EQ(not_a_directory.status, 2);
  EXPECT_THAT(not_a_directory.err, HasSubstr("plain: exists and is not a directory"));
  const CliResult under_a_file = quell("run " + example_case("two_link") + " -o plain/out");
  EXPECT_EQ(under_a_file.status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(RunBadInput, DisturbanceAsAControl) {
  expect_rejected(two_link_case("controller:\n  type: hinf\n  controls: [d]\n"
                                "  weights: {performance: 1, effort: 1}\n"
                                "disturbance: {input: d, dt: 0.001, duration: 0.1}\n"),
                  "bad.yaml:7:13: controller.controls: 'd' is the disturbance input");
}

// Oracle: a run that fails in a late stage (the controller's output relative to a DOF the modal
// table does not have, found when the control plant is built) names the case and the stage,
// leaves the earlier OUT as it was and no temporary directory.
TEST_F(RunBadInput, LateFailureKeepsTheEarlierOutput) {
  fs::create_directory(dir_ / "out");
  file("out/keep.txt", "an earlier run\n");
  file("bad.yaml", two_link_case("controller:\n  type: hinf\n  controls: [tau1, tau2]\n"
                                 "  relative_to: nowhere\n  weights: {performance: 1, effort: 1}\n"
                                 "disturbance: {input: d, dt: 0.001, duration: 0.1}\n"));
  const CliResult run = quell("run bad.yaml -o out");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr("bad.yaml: controller design"));
  EXPECT_THAT(run.err, HasSubstr("nowhere"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "keep.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "out"), fs::directory_iterator()), 1);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 4);
}

}  // namespace
}  // namespace quell
