// `quell run` with an `uncertainty:` block (examples/two_link/case_robust.yaml): the report's
// robust stability margin of the joint-angle H∞ design under the tip payload 0–0.2 kg and the
// hinge-2 stiffness ±50 %. Oracle, a second path: `quell robstab PLANT --controller K --param ...`
// of the same plant, controller (the run's controller.mat) and parameters, the plant written in
// other coordinates x = V q (V = I with its first row the tip's modal row), where the payload is a
// lumped mass on DOF 0 (φᵀV⁻¹ = e₀ᵀ) and mode 2's stiffness a spring from DOF 1 to ground.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "one_line_errors.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/model_file.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/second_order_model.hpp"
#include "quell_test/spec_lists.hpp"
#include "quell_test/thesis_models.hpp"

namespace quell {
namespace {

// Both paths bound μ on the same grid (the poles of similar realizations) with the same seed;
// they differ by the rounding of the two realizations, which the peak μ ≈ 3.5e3 (on a closed-loop
// pole 1.5e-9 from the axis) amplifies: measured 1.04e-6 relative.
constexpr double kSamePlant = 1e-5;
// The payload's range is skewed (nominal 0): robstab's margin is a search over the levels that
// stops at a relative width of 1e-3 (robstab.cpp), and the two coordinate systems take it
// through different levels.
constexpr double kSameLevelSearch = 1e-3;

TEST_F(CliTest, RunUncertaintyMarginEqualsRobstabOfTheSamePlant) {
  const CliResult run = quell("run '" + kSource + "/examples/two_link/case_robust.yaml' -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream in(dir_ / "out" / "results.json");
  const nlohmann::json r = nlohmann::json::parse(in)["robust"];
  ASSERT_TRUE(r["nominal_stable"].get<bool>()) << r.dump();
  std::cout << "case_robust: margin [" << r["lower"] << ", " << r["upper"] << "], destabilizing "
            << r["destabilizing"] << ", Monte Carlo " << r["monte_carlo"]["stable"] << "/"
            << r["monte_carlo"]["samples"] << "\n";

  // The arm as M q̈ + C q̇ + K q = F [τ1; τ2], [tip; θ1; θ2] = Cd q, in x = V q.
  const SecondOrderSystem arm =
      testing::two_link_second_order(20, {"tip=tip_disp", "theta1=hinge_rot", "theta2=middle_rot"});
  Matrix V = Matrix::Identity(arm.n(), arm.n());
  V.row(0) = arm.Cd.row(0);
  const Matrix Vi = V.inverse();
  write_matrices(dir_ / "arm.json", {{"M", Vi.transpose() * Matrix(arm.M) * Vi},
                                     {"C", Vi.transpose() * Matrix(arm.C) * Vi},
                                     {"K", Vi.transpose() * Matrix(arm.K) * Vi},
                                     {"F", Vi.transpose() * arm.F.rightCols(2)},
                                     {"Cd", arm.Cd * Vi}});
  const StateSpace K = read_model((dir_ / "out" / "controller.mat").string());  // u = K y
  write_model(StateSpace(K.A(), K.B(), -K.C(), -K.D()), dir_ / "K.mat");        // u = −K y
  const CliResult robstab = quell(
      "robstab arm.json --controller K.mat --param mass,payload,0,0,0.2,0 "
      "--param spring,k2,1,0.5,1.5,1,-1 --seed 2026 --samples 200 --json");
  ASSERT_EQ(robstab.status, 0) << robstab.err;
  const nlohmann::json s = nlohmann::json::parse(robstab.out);
  EXPECT_NEAR(r["lower"].get<double>() / s["lower"].get<double>(), 1.0, kSameLevelSearch);
  // The payload's nominal is its range's end: the stage certifies no margin over every frequency
  // (a certified level search, which quell robstab --certify runs) and says so.
  EXPECT_TRUE(r["certified_lower"].is_null());
  EXPECT_NE(r["warnings"].dump().find("no margin certified over every frequency"),
            std::string::npos);
  EXPECT_NEAR(
      r["peak_mu_upper_frequency"].get<double>() / s["peak_mu_upper_frequency"].get<double>(), 1.0,
      kSamePlant);
  EXPECT_EQ(r["monte_carlo"]["stable"], s["monte_carlo"]["stable"]);
}

// The cantilever's LQG design (examples/cantilever/case.yaml) under a tip mass 0–0.05 kg and mode
// 2's stiffness ±10 %: the report's worst-case gain of u → tip (the disturbance enters with the
// control) equals `quell wcgain` of the same plant in x = V q (V as above: the tip mass a lumped
// mass on DOF 0, mode 2's stiffness a spring from DOF 1 to ground), the run's controller and the
// same seed. Both search the same box from the same starts on the poles of similar realizations.
TEST_F(CliTest, RunWorstCaseGainEqualsWcgainOfTheSamePlant) {
  std::ifstream in(kSource + "/examples/cantilever/case.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string table = kSource + "/examples/cantilever/cantilever_modes.csv";
  text.replace(text.find("cantilever_modes.csv"), std::string("cantilever_modes.csv").size(),
               table);
  file("case.yaml", text +
                        "uncertainty:\n  parameters:\n    - {name: m, mass: y, range: [0, 0.05]}\n"
                        "    - {name: k2, stiffness: 2, percent: 10}\n  samples: 20\n  seed: 7\n");
  const CliResult run = quell("run case.yaml -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream results(dir_ / "out" / "results.json");
  const nlohmann::json r = nlohmann::json::parse(results)["robust"];
  ASSERT_TRUE(r.contains("worst_case")) << r.dump();
  const nlohmann::json& w = r["worst_case"];
  std::cout << "cantilever: worst-case gain " << w["gain"] << " at " << w["frequency"]
            << " rad/s, parameters " << w["parameters"] << ", nominal " << w["nominal"]
            << "; tip RMS " << r["monte_carlo"]["performance_rms"] << "\n";
  EXPECT_TRUE(fs::exists(dir_ / "out" / "worst_case.svg"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "rms_histogram.svg"));

  const SecondOrderSystem beam =
      second_order_model(read_modal_table(table), testing::inputs({"u=rot_L6"}),
                         testing::outputs({"y=tip_disp"}), ModalDamping::uniform(0.02));
  Matrix V = Matrix::Identity(beam.n(), beam.n());
  V.row(0) = beam.Cd.row(0);
  const Matrix Vi = V.inverse();
  write_matrices(dir_ / "beam.json", {{"M", Vi.transpose() * Matrix(beam.M) * Vi},
                                      {"C", Vi.transpose() * Matrix(beam.C) * Vi},
                                      {"K", Vi.transpose() * Matrix(beam.K) * Vi},
                                      {"F", Vi.transpose() * beam.F.replicate(1, 2)},
                                      {"Cd", beam.Cd.replicate(2, 1) * Vi}});
  const StateSpace K = read_model((dir_ / "out" / "controller.mat").string());  // u = K y
  write_model(StateSpace(K.A(), K.B(), -K.C(), -K.D()), dir_ / "K.mat");        // u = −K y
  const nlohmann::json& k2 = r["parameters"][1];
  const CliResult wcgain = quell(fmt::format(
      "wcgain beam.json --controller K.mat --param mass,m,0,0,0.05,0 --param "
      "spring,k2,{:.17g},{:.17g},{:.17g},1,-1 --seed 7 --json",
      k2["nominal"].get<double>(), k2["lower"].get<double>(), k2["upper"].get<double>()));
  ASSERT_EQ(wcgain.status, 0) << wcgain.err;
  const nlohmann::json c = nlohmann::json::parse(wcgain.out);
  EXPECT_NEAR(w["gain"].get<double>() / c["lower"].get<double>(), 1.0, kSamePlant);
  EXPECT_NEAR(w["frequency"].get<double>() / c["lower_frequency"].get<double>(), 1.0, kSamePlant);
  EXPECT_NEAR(w["upper"].get<double>() / c["upper"].get<double>(), 1.0, kSamePlant);
  EXPECT_NEAR(w["nominal"].get<double>() / c["nominal"].get<double>(), 1.0, kSamePlant);
  EXPECT_NEAR(w["parameters"]["m"].get<double>(), c["worst"]["m"].get<double>(), kSamePlant * 0.05);
  EXPECT_NEAR(w["parameters"]["k2"].get<double>() / c["worst"]["k2"].get<double>(), 1.0,
              kSamePlant);
}

// Bad input: an empty range (read with the case: one line), a mode the model does not have and a
// range that does not hold its nominal (found by the stage: the error line after the progress
// lines); exit 2 and OUT not written in each case.
TEST_F(CliTest, RunUncertaintyBadInputIsOneLineAndExitTwo) {
  const auto with = [&](const std::string& name, const std::string& parameter) {
    std::ifstream in(kSource + "/examples/two_link/case_robust.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text = text.substr(0, text.find("\nuncertainty:") + 1) + "uncertainty:\n  parameters:\n    - " +
           parameter + "\n";
    const std::string source = kSource + "/examples/two_link/twolink_modes.csv";
    text.replace(text.find("twolink_modes.csv"), std::string("twolink_modes.csv").size(), source);
    file(name, text);
    return "run " + name + " -o out";
  };
  const std::string empty = with("empty.yaml", "{name: m, mass: tip, range: [0.2, 0.2]}");
  const std::string mode = with("mode.yaml", "{name: k, stiffness: 99, percent: 5}");
  const std::string outside = with("outside.yaml", "{name: m, mass: tip, range: [0.1, 0.2]}");
  const std::string no_delay = with("no_delay.yaml", "{name: delay, delay: 0}");
  const std::string not_a_control =
      with("not_a_control.yaml", "{name: delay, delay: 2.0e-3, inputs: [tau1, tip]}");
  expect_one_line_errors({{empty.c_str(),
                           "uncertainty.parameters.range: m: expected [lower, "
                           "upper] with lower < upper"},
                          {no_delay.c_str(), "uncertainty.parameters.delay"},
                          {not_a_control.c_str(),
                           "uncertainty.parameters.inputs: 'tip' is not a control input of the "
                           "controller"}},
                         [&](const std::string& args) { return quell(args); });
  // Found by the stage: after the progress lines, one error line naming the case and the stage.
  for (const auto& [args, message] :
       {std::pair{mode, "uncertainty: k: stiffness of mode 99, but the model has 20 modes"},
        std::pair{outside,
                  "uncertain parameter 'm': the nominal 0 is outside its range [0.1, "
                  "0.2]"}}) {
    const CliResult run = quell(args);
    EXPECT_EQ(run.status, 2) << args;
    const std::string last = run.err.substr(run.err.rfind("quell: error: "));
    EXPECT_NE(last.find("robust stability over the uncertain parameters"), std::string::npos);
    EXPECT_NE(last.find(message), std::string::npos) << last;
    EXPECT_EQ(std::count(last.begin(), last.end(), '\n'), 1) << last;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// The model array over the pose (examples/five_dof_arm/case_robust.yaml: case.yaml's LQG under a
// payload of 0–0.5 kg), here at the design pose and q3 = 5°. Oracles: (1) each pose's nominal
// loop, a second path: `quell ss arm.yaml --pose ...` (the modal state space, not the LFT) closed
// with the run's controller.mat, its rightmost pole and its stability; (2) the entry at the case's
// own pose is the case's robust result (same numbers); (3) the certified margin's destabilizing
// payload puts a pole of the loop rebuilt with it on the axis (axis_distance ≤ 1 %), where the
// grid's margin alone (uncertainty.certify: false) claims stability well beyond that payload.
TEST_F(CliTest, RunPosesAreTheModelRebuiltAtEachPose) {
  const std::string dir = kSource + "/examples/five_dof_arm/";
  std::ifstream in(dir + "case_robust.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string name : {"arm.yaml", "terrain.csv"})
    text.replace(text.find(name), name.size(), dir + name);
  const std::string poses = R"(["q3=-10:5:10deg", {q4: -0.1}, {q4: 0.1}])";
  text.replace(text.find(poses), poses.size(), R"(["q3=0:5:5deg"])");
  text.replace(text.find("samples: 50"), std::string("samples: 50").size(), "samples: 10");
  file("case.yaml", text);
  const CliResult run = quell("run case.yaml -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream results(dir_ / "out" / "results.json");
  const nlohmann::json r = nlohmann::json::parse(results)["robust"];
  ASSERT_EQ(r["poses"].size(), 2u) << r.dump();
  std::cout << "five_dof_arm: margin [" << r["lower"] << ", " << r["upper"] << "], certified "
            << r["certified_lower"] << ", destabilizing " << r["destabilizing"] << "\n";

  const StateSpace K = read_model((dir_ / "out" / "controller.mat").string());  // m3 = K tip
  const std::vector<std::string> pose_args{"q3=0deg,q4=0", "q3=5deg,q4=0"};
  for (std::size_t k = 0; k < pose_args.size(); ++k) {
    const nlohmann::json& p = r["poses"][k];
    const CliResult ss =
        quell("ss '" + dir + "arm.yaml' --pose " + pose_args[k] +
              " --modes 20 --zeta 0.02 --inputs 'ab=base(uz):disturbance' 'm2=torque(swing@0:ry, "
              "shoulder:ry)' 'm3=torque(elbow:ry, swing@L:ry)' --outputs 'tip=ee:uz:rel' -o g.mat");
    ASSERT_EQ(ss.status, 0) << ss.err;
    const ComplexVector loop = poles(lft(subsystem(read_model((dir_ / "g.mat").string()),
                                                   std::vector<Index>{0}, std::vector<Index>{2}),
                                         K));
    const Index i =
        Index(std::max_element(loop.begin(), loop.end(),
                               [](Complex a, Complex b) { return a.real() < b.real(); }) -
              loop.begin());
    std::cout << p["pose"] << ": nominal pole " << p["nominal_pole"] << ", by quell ss " << loop(i)
              << "\n";
    EXPECT_EQ(p["nominal_stable"].get<bool>(), loop(i).real() < 0.0) << p["pose"];
    EXPECT_NEAR(p["nominal_pole"][0].get<double>(), loop(i).real(), 1e-6 * std::abs(loop(i)));
    EXPECT_NEAR(std::abs(p["nominal_pole"][1].get<double>()), std::abs(loop(i).imag()),
                1e-6 * std::abs(loop(i)));
  }
  const nlohmann::json& own = r["poses"][0];
  EXPECT_EQ(own["pose"], "q3=0 deg,q4=0 m");
  for (const char* field : {"lower", "upper", "certified_lower", "destabilizing", "monte_carlo"})
    EXPECT_EQ(own[field], r[field]) << field;
  EXPECT_EQ(r["worst_pose"], r["poses"][1]["nominal_stable"].get<bool>() ? 0 : 1);
  // (3) Certified: the grid alone (uncertainty.certify: false) stepped over this payload's spike.
  EXPECT_LE(r["certified_lower"].get<double>(), r["lower"].get<double>());
  EXPECT_LE(r["axis_distance"].get<double>(), 0.01);
  EXPECT_NEAR(r["destabilizing"]["payload"].get<double>(), 0.5 * r["upper"].get<double>(), 1e-12);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "robust_poses.svg"));

  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"certify: true", "certify: false"}, {R"(poses: ["q3=0:5:5deg"])", ""}})
    text.replace(text.find(from), from.size(), to);
  file("grid.yaml", text);
  const CliResult grid = quell("run grid.yaml -o grid");
  ASSERT_EQ(grid.status, 0) << grid.err;
  std::ifstream grid_results(dir_ / "grid" / "results.json");
  const nlohmann::json g = nlohmann::json::parse(grid_results)["robust"];
  std::cout << "five_dof_arm on the grid alone: margin [" << g["lower"] << ", " << g["upper"]
            << "]\n";
  EXPECT_GT(g["lower"].get<double>(), 2.0 * r["upper"].get<double>());
  EXPECT_TRUE(g["certified_lower"].is_null());
  EXPECT_NE(g["warnings"].dump().find("uncertainty.certify: false"), std::string::npos);
}

}  // namespace
}  // namespace quell
