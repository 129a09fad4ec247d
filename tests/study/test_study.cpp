// The study module without the command line: the case reader's messages (file:line:column: field,
// the case's text counted by hand), paths resolved against the case file, run_study on the
// thesis cantilever (examples/cantilever/case.yaml) against the same design made directly with
// the library (read_modal_table, modal_state_space, reduce, lqg, close_loop, norm_hinf: a second
// path through the numbers) and against the figures tests/cli/test_cli_run.cpp expects of
// `quell run`, the progress callback, and the control plant against a second construction.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/base/error.hpp"
#include "quell/control/lqg.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/io/csv.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell/simulation/time_response.hpp"
#include "quell/study/case_reader.hpp"
#include "quell/study/control_plant.hpp"
#include "quell/study/model_stage.hpp"
#include "quell/study/run_study.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/structures.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell::study {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// The message of the FileError `parse` throws.
template <class F>
std::string file_error(F parse) {
  try {
    parse();
  } catch (const FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no FileError";
  return "";
}

std::string cantilever_dir() { return testing::example("cantilever").string(); }

// Oracle: the place of the typo in the text (line 4, column 3) and the nearest valid key.
TEST(CaseReader, TypoNamesFileLineColumnAndTheNearestKey) {
  const std::string text =
      "model:\n  source: cantilever_modes.csv\n  inputs: [u=rot_L6]\n  outptus: [y=tip_disp]\n";
  EXPECT_THAT(file_error([&] { parse_case(text, cantilever_dir() + "/typo.yaml"); }),
              HasSubstr("typo.yaml:4:3: model.outptus: unknown key (did you mean 'outputs'?)"));
}

// Oracle: line 2, column 11 is where the file name starts; the message gives the resolved path.
TEST(CaseReader, MissingFileIsAnErrorAtItsField) {
  const std::string text = "model:\n  source: nowhere.csv\n  inputs: [a=x]\n  outputs: [y=z]\n";
  EXPECT_THAT(file_error([&] { parse_case(text, "some/dir/case.yaml"); }),
              HasSubstr("case.yaml:2:11: model.source: no such file: some/dir/nowhere.csv"));
}

// Oracle: today's bent 2L2JM (the nodal model drawn at θ2 = 60°) has the frequencies of the
// shipped chain at `model.pose: {q2: 60deg}`; a pose outside the range is an error at its field
// (line 5, column 9, counted by hand).
TEST(CaseReader, ModelPoseOfAStructure) {
  constexpr double kSameModel = 1e-9;  // the same model, nodes placed two ways
  const std::string dir = testing::example("two_link").string();
  const auto text = [](const std::string& pose) {
    return "model:\n  source: structure.yaml\n  inputs: [tau=joint1:rz]\n  outputs: [tip:uy]\n"
           "  pose: " +
           pose + "\n  modes: 8\n";
  };
  const StudyModel posed = model_stage(parse_case(text("{q2: 60deg}"), dir + "/p.yaml").model);
  const fem::FeModel bent =
      fem::assemble(fem::parse_structure(testing::bent_two_link_yaml(42, std::numbers::pi / 3.0)));
  const ModalSolution solution = modal_analysis(bent, {.modes = 8});
  for (Eigen::Index k = 2; k < 8; ++k)
    EXPECT_NEAR(posed.modes.frequencies_hz()(k) / (solution.omega(k) / (2 * std::numbers::pi)), 1.0,
                kSameModel);
  EXPECT_EQ(parse_case(text("\"q2=1.0\""), dir + "/p.yaml").model.pose, "q2=1.0");
  EXPECT_THAT(file_error([&] { parse_case(text("{q2: 200deg}"), dir + "/p.yaml"); }),
              HasSubstr("p.yaml:5:9: model.pose: pose: q2 = 200 deg is outside its range"));
  // free_joints: [] locks joint 2: one rigid mode instead of two (the pinned base)
  const std::string locked =
      "model:\n  source: structure.yaml\n  inputs: [tau=joint1:rz]\n"
      "  outputs: [tip:uy]\n  free_joints: []\n  modes: 4\n";
  const StudySpec spec = parse_case(locked, dir + "/p.yaml");
  EXPECT_EQ(spec.model.free_joints, "none");
  EXPECT_EQ(model_stage(spec.model).modes.rigid_modes(), 1);
  std::string unknown = locked;
  unknown.replace(unknown.find("[]"), 2, "[q5]");
  EXPECT_THAT(file_error([&] { parse_case(unknown, dir + "/p.yaml"); }),
              HasSubstr("p.yaml:5:16: model.free_joints: free joints: unknown joint 'q5'"));
}

TEST(CaseReader, UnreadableCaseFile) {
  EXPECT_THAT(file_error([] { read_case_file("/no/such/dir/case.yaml"); }),
              HasSubstr("/no/such/dir/case.yaml: cannot open the case file"));
}

// Oracle: the field of each section given as a scalar (7, on line 5 at column 1 + the key's
// length + 2); yaml-cpp throws BadSubscript, not a quell error, when a scalar is subscripted
// (the fuzz harness found `identify: 7`).
TEST(CaseReader, AScalarWhereAMapIsExpectedNamesTheField) {
  const std::string model =
      "model:\n  source: cantilever_modes.csv\n  inputs: [u=rot_L6, "
      "\"d=tip_disp:disturbance\"]\n  outputs: [y=tip_disp]\n";
  const std::string file = cantilever_dir() + "/s.yaml";
  for (const std::string section :
       {"reduction", "excitation", "reference", "controller", "disturbance", "vibration",
        "hardware", "identify", "uncertainty"})
    EXPECT_THAT(file_error([&] { parse_case(model + section + ": 7\n", file); }),
                HasSubstr(fmt::format("s.yaml:5:{}: {}: ", section.size() + 3, section)));
  EXPECT_THAT(file_error([&] { parse_case("model: 7\n", file); }),
              HasSubstr("s.yaml:1:8: model: "));
  EXPECT_THAT(file_error([&] { parse_case("7\n", file); }), HasSubstr("s.yaml:1:1: case: "));
}

// Oracle: the places of the faults in the text, counted by hand (line 8 column 14: the name in
// the list; line 12 column 12: the noise list).
TEST(CaseReader, MeasuredOutputsAndTheirNoiseWeights) {
  const auto text = [](const std::string& measured, const std::string& noise) {
    return "model:\n  source: cantilever_modes.csv\n  inputs: [u=rot_L6, "
           "\"d=tip_disp:disturbance\"]\n"
           "  outputs: [y=tip_disp, r=rot_L6]\ncontroller:\n  type: hinf\n  controls: [u]\n"
           "  measured: [" +
           measured +
           "]\n  weights:\n    performance: 1\n    effort: 1\n"
           "    noise: " +
           noise + "\ndisturbance: {input: d, dt: 0.001, duration: 0.1}\n";
  };
  const std::string file = cantilever_dir() + "/m.yaml";
  const StudySpec spec = parse_case(text("r", "[1.0e-5, 1.0e-4]"), file);
  EXPECT_EQ(spec.controller->measured, std::vector<std::string>{"r"});
  EXPECT_EQ(spec.controller->hinf.noise.size(), 2u);
  EXPECT_THAT(file_error([&] { parse_case(text("rr", "1"), file); }),
              HasSubstr("m.yaml:8:14: controller.measured: 'rr' is not an output of the model"));
  EXPECT_THAT(file_error([&] { parse_case(text("r", "[1, 2, 3]"), file); }),
              HasSubstr("m.yaml:12:12: controller.weights.noise: expected one weight for every "
                        "measured output or a list of 2 (the output, then measured), got 3"));
  EXPECT_THAT(file_error([&] { parse_case(text("y", "1"), file); }),
              HasSubstr("m.yaml:8:14: controller.measured: 'y' is measured twice"));
}

// Oracle: the fields read back, and the places of the faults counted by hand (line 9: the
// parameter's entry, column 7; its range at column 33; its output at column 23).
TEST(CaseReader, UncertaintyParameters) {
  const auto text = [](const std::string& parameter) {
    return "model:\n  source: cantilever_modes.csv\n  inputs: [u=rot_L6, "
           "\"d=tip_disp:disturbance\"]\n  outputs: [y=tip_disp]\n"
           "controller: {type: lqg, control_input: u}\n"
           "disturbance: {input: d, dt: 0.001, duration: 0.1}\n"
           "uncertainty:\n  parameters:\n    - " +
           parameter + "\n    - {name: k1, stiffness: 1, percent: 10}\n  samples: 50\n";
  };
  const std::string file = cantilever_dir() + "/u.yaml";
  const StudySpec spec = parse_case(text("{name: m, mass: y, range: [0, 0.5]}"), file);
  ASSERT_TRUE(spec.uncertainty.has_value());
  const auto& p = spec.uncertainty->parameters;
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].kind, UncertainParameterSpec::Kind::mass);
  EXPECT_EQ(p[0].output, "y");
  EXPECT_EQ(*p[0].upper, 0.5);
  EXPECT_EQ(p[1].kind, UncertainParameterSpec::Kind::stiffness);
  EXPECT_EQ(p[1].mode, 1);
  EXPECT_EQ(*p[1].percent, 10.0);
  EXPECT_EQ(spec.uncertainty->samples, 50);
  EXPECT_THAT(file_error([&] { parse_case(text("{name: m, mass: y, range: [0.5, 0]}"), file); }),
              HasSubstr("u.yaml:9:33: uncertainty.parameters.range: m: expected [lower, upper] "
                        "with lower < upper"));
  EXPECT_THAT(file_error([&] { parse_case(text("{name: m, mass: tip, range: [0, 1]}"), file); }),
              HasSubstr("u.yaml:9:23: uncertainty.parameters.mass: 'tip' is not an output of the "
                        "model"));
  EXPECT_THAT(file_error([&] { parse_case(text("{name: m, mass: y, stiffness: 1}"), file); }),
              HasSubstr("u.yaml:9:7: uncertainty.parameters: m: give exactly one of mass (an "
                        "output), stiffness (a mode), damping (a mode) and gain (an input)"));
  EXPECT_THAT(file_error([&] { parse_case(text("{name: k1, stiffness: 2, percent: 5}"), file); }),
              HasSubstr("uncertainty.parameters: 'k1' is named twice"));
  const StudySpec gain = parse_case(text("{name: g, gain: u, percent: 20}"), file);
  EXPECT_EQ(gain.uncertainty->parameters[0].kind, UncertainParameterSpec::Kind::gain);
  EXPECT_EQ(gain.uncertainty->parameters[0].input, "u");
  EXPECT_THAT(file_error([&] { parse_case(text("{name: g, gain: y, percent: 20}"), file); }),
              HasSubstr("u.yaml:9:23: uncertainty.parameters.gain: 'y' is not an input of the "
                        "model"));
}

// `uncertainty.poses` over quell's 5-DOF arm at the case's pose {q3: 0deg, q4: 0}: a sweep of q3
// and a pose naming q4 alone, each over the case's pose. Oracle: the poses read back by
// fem::parse_pose to the values written (radians and metres), the labels as fem::format_pose
// spells them, and the places of the faults: a modal table has no pose, an unknown joint, a value
// outside its range.
TEST(CaseReader, UncertaintyPosesAreTheCasePoseWithTheEntrysJoints) {
  const std::string dir = testing::example("five_dof_arm").string();
  const auto text = [](const std::string& source, const std::string& poses) {
    return "model:\n  source: " + source +
           "\n  pose: {q3: 0deg, q4: 0.0}\n  inputs: [\"ab=base(uz):disturbance\", "
           "\"m3=torque(elbow:ry, swing@L:ry)\"]\n  outputs: [\"tip=ee:uz:rel\"]\n"
           "controller: {type: lqg, control_input: m3}\n"
           "disturbance: {input: ab, dt: 0.001, duration: 0.1}\n"
           "uncertainty:\n  parameters:\n    - {name: m, mass: tip, range: [0, 1]}\n"
           "  certify: false\n  poses: " +
           poses + "\n";
  };
  const StudySpec spec =
      parse_case(text("arm.yaml", "[\"q3=-10:10:10deg\", {q4: 0.25}]"), dir + "/p.yaml");
  ASSERT_TRUE(spec.uncertainty.has_value());
  EXPECT_EQ(spec.uncertainty->certify, std::optional<bool>(false));
  const std::vector<UncertainPose>& poses = spec.uncertainty->poses;
  ASSERT_EQ(poses.size(), 4u);
  const fem::Structure arm = fem::read_structure(dir + "/arm.yaml");
  const double degree = std::numbers::pi / 180.0;
  const std::vector<std::pair<double, double>> expected{
      {-10 * degree, 0.0}, {0.0, 0.0}, {10 * degree, 0.0}, {0.0, 0.25}};
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const fem::Pose p = fem::parse_pose(arm, poses[k].pose);
    EXPECT_NEAR(p.values.at("q3"), expected[k].first, 1e-15) << poses[k].pose;
    EXPECT_EQ(p.values.at("q4"), expected[k].second) << poses[k].pose;
  }
  EXPECT_EQ(poses[0].label, "q3=-10 deg,q4=0 m");
  EXPECT_EQ(poses[3].label, "q3=0 deg,q4=0.25 m");
  EXPECT_THAT(file_error([&] { parse_case(text("arm.yaml", "[{q9: 1deg}]"), dir + "/p.yaml"); }),
              AllOf(HasSubstr("p.yaml:12:11: uncertainty.poses:"), HasSubstr("'q9'")));
  EXPECT_THAT(
      file_error([&] { parse_case(text("arm.yaml", "[\"q3=0:10:900deg\"]"), dir + "/p.yaml"); }),
      HasSubstr("uncertainty.poses"));
  EXPECT_THAT(file_error([&] {
                std::string table = text("../five_dof/fivedof_modes.csv", "[{q3: 1deg}]");
                const std::string pose = "  pose: {q3: 0deg, q4: 0.0}\n";
                parse_case(table.erase(table.find(pose), pose.size()), dir + "/p.yaml");
              }),
              HasSubstr("uncertainty.poses needs a structure file (.yaml) as the model's source"));
  EXPECT_THAT(file_error([&] { parse_case(text("arm.yaml", "[]"), dir + "/p.yaml"); }),
              HasSubstr("uncertainty.poses: expected a list of poses"));
}

// Oracle: the documented defaults (docs/case-file.md) and the resolution against the source
// name's directory; the title defaults to the source name's stem.
TEST(CaseReader, DefaultsAndRelativePaths) {
  const std::string text =
      "model:\n  source: cantilever_modes.csv\n  inputs: [u=rot_L6]\n  outputs: [y=tip_disp]\n";
  const StudySpec spec = parse_case(text, cantilever_dir() + "/mine.yaml");
  EXPECT_EQ(spec.title, "mine");
  EXPECT_EQ(spec.model.source, cantilever_dir() + "/cantilever_modes.csv");
  EXPECT_EQ(spec.model.zeta, 5e-5);
  EXPECT_FALSE(spec.reduction || spec.excitation || spec.controller || spec.hardware);
  EXPECT_EQ(stage_count(spec), 1);
}

// The case's design made directly with the library: the 40-state cantilever at ζ = 0.02, the
// 4-state BMDC model, the LQG of the case (Qy = 1e7, R = 1, Qn = 1, Rn = 1e-10) and its loop
// around the full plant (thesis section 4.2; tests/control/test_cantilever_lqr.cpp).
struct DirectDesign {
  double reduction_db;       // H∞ of the tip, open − closed (dB)
  double worst_pole_margin;  // of the full closed loop
};

DirectDesign direct_cantilever_design() {
  const ModalModel modes = read_modal_table(cantilever_dir() + "/cantilever_modes.csv");
  const StateSpace full =
      modal_state_space(modes, {parse_input_spec("u=rot_L6")}, {parse_output_spec("y=tip_disp")},
                        ModalDamping::uniform(0.02))
          .sys;
  const StateSpace reduced = reduce(full, {.method = ReductionMethod::match_dc, .order = 4}).sys;
  const Matrix one = Matrix::Constant(1, 1, 1.0);
  const QuadraticWeights w = output_weights(reduced, Matrix::Constant(1, 1, 1e7), one);
  const LqgDesign design =
      lqg(reduced, {.Q = w.Q, .R = w.R, .N = w.N, .Qn = one, .Rn = Matrix::Constant(1, 1, 1e-10)});
  const ClosedLoop loop = close_loop(full, design.controller, {0}, {0});
  const auto db = [](const StateSpace& sys) { return 20.0 * std::log10(norm_hinf(sys).value); };
  return {db(full) - db(subsystem(loop.sys, {0}, std::vector<Eigen::Index>{0})),
          loop.worst_pole_margin};
}

// Two computations of one H∞ norm (AB13DD each, on differently assembled loops) agree to far
// better than this; 1e-6 dB is ~1e-7 relative.
constexpr double kSameNormDb = 1e-6;
// The closed-loop poles of two assemblies of one loop agree to rounding (the largest |λ| is
// ~1e4 rad/s, rounding ~1e-12 of it).
constexpr double kSamePole = 1e-6;

TEST(RunStudy, CantileverAgainstTheLibraryDirectlyAndTheCliFigures) {
  const StudySpec spec = read_case_file(cantilever_dir() + "/case.yaml");
  std::vector<StageProgress> seen;
  const StudyResult r = run_study(spec, [&](const StageProgress& p) { seen.push_back(p); });
  // model, reduction, comparison, controller, vibration
  ASSERT_EQ(seen.size(), 5u);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_EQ(seen[k].index, int(k) + 1);
    EXPECT_EQ(seen[k].count, 5);
  }
  EXPECT_EQ(seen[0].name, "model and modal state space");
  EXPECT_EQ(seen[3].name, "controller design and verification on the full model");
  // The figures of tests/cli/test_cli_run.cpp RunCantileverCase.
  EXPECT_EQ(r.model.full.sys.nx(), 40);
  ASSERT_TRUE(r.reduction && r.comparison && r.controller && r.vibration);
  EXPECT_EQ(r.reduction->reduced.order, 4);
  EXPECT_LT(*r.reduction->reduced.dc_gain_error, 1e-12);
  EXPECT_LE(*r.reduction->reduced.hinf_error, *r.reduction->reduced.error_bound);
  ASSERT_EQ(r.comparison->models, (std::vector<std::string>{"full", "reduced", "truncated"}));
  const Vector& nrms = r.comparison->errors->normalized_rms;
  EXPECT_LT(nrms(0), nrms(1));
  EXPECT_LT(nrms(1), nrms(2));
  const StudyController& k = *r.controller;
  EXPECT_TRUE(k.loops.full_closed.analysis.stable);
  EXPECT_TRUE(k.loops.reduced_closed.analysis.stable);
  EXPECT_LT(k.peak_ratio, 1.0);
  // The second path: the same design made directly.
  const DirectDesign direct = direct_cantilever_design();
  ASSERT_TRUE(k.reduction_db);
  EXPECT_NEAR(*k.reduction_db, direct.reduction_db, kSameNormDb);
  EXPECT_NEAR(*k.reduction_db, 27.9, 0.1);  // the CLI test's and test_cantilever_lqr's figure
  EXPECT_NEAR(k.loops.full_closed.analysis.worst_pole_margin, direct.worst_pole_margin, kSamePole);
  EXPECT_EQ(k.loop_sigma.rows(), k.f_hz.size());
  EXPECT_FALSE(r.hardware);
}

// Oracle: the stage that fails (the control plant relative to a DOF the table does not have) is
// named after the case file, as `quell run` prints it.
TEST(RunStudy, FailureNamesTheCaseAndTheStage) {
  const std::string text =
      "model:\n  source: cantilever_modes.csv\n  inputs: [u=rot_L6]\n  outputs: [y=tip_disp]\n"
      "controller:\n  type: lqg\n  control_input: u\n  relative_to: nowhere\n"
      "disturbance: {input: u, dt: 0.001, duration: 0.1}\n";
  const StudySpec spec = parse_case(text, cantilever_dir() + "/late.yaml");
  const std::string message = file_error([&] { run_study(spec); });
  EXPECT_THAT(message, HasSubstr("late.yaml: controller design and verification on the full "
                                 "model: "));
  EXPECT_THAT(message, HasSubstr("nowhere"));
}

// Largest difference of two frequency responses over w.
double response_difference(const StateSpace& a, const StateSpace& b, const Vector& w) {
  const FrequencyResponse ra = freqresp(a, w), rb = freqresp(b, w);
  double worst = 0.0;
  for (std::size_t i = 0; i < ra.response.size(); ++i)
    worst = std::max(worst, (ra.response[i] - rb.response[i]).cwiseAbs().maxCoeff());
  return worst;
}

// Rounding of responses of size ~1e-3 m/(N·m) (the cantilever's static tip compliance).
constexpr double kSameResponse = 1e-12;

// Oracle: the relative output is the difference of the two absolute outputs of one modal state
// space (a second construction), and the modes the output does not see are gone.
TEST(ControlPlant, RelativeOutputIsTheDifferenceOfTheAbsoluteOnes) {
  const ModelSpec model{.source = cantilever_dir() + "/cantilever_modes.csv",
                        .inputs = {"u=rot_L6"},
                        .outputs = {"y=tip_disp"},
                        .zeta = 0.02};
  const ModalModel modes = imported_modes(model);
  const PlantSpecs specs = plant_specs(model);
  const StateSpace full =
      modal_state_space(modes, specs.inputs, specs.outputs, modal_damping(model)).sys;
  const std::string base_dof = modes.dofs().front();
  const StateSpace relative = control_plant(model, modes, specs, full, "y", base_dof, {});
  EXPECT_EQ(relative.output_names(), std::vector<std::string>{"y_rel"});
  const StateSpace both = modal_state_space(modes, specs.inputs,
                                            {specs.outputs.front(), {.name = "b", .dof = base_dof}},
                                            modal_damping(model))
                              .sys;
  const StateSpace difference = series(both, StateSpace::gain(Matrix{{1.0, -1.0}}));
  const Vector w = logspace_frequencies(1.0, 1e4, 50);
  EXPECT_LT(response_difference(relative, difference, w), kSameResponse);
  EXPECT_LE(relative.nx(), full.nx());
  // Without relative_to and extra outputs: the subsystem of the full plant itself.
  EXPECT_EQ(control_plant(model, modes, specs, full, "y", "", {}).A(), full.A());
}

// Oracle: a hand-made two-mode model whose second mode has a node at the output DOF; removing
// that mode leaves the response unchanged (a closed form: the mode's residue is zero there).
TEST(ControlPlant, WithoutUnseenModesDropsExactlyTheModesWithZeroOutputColumns) {
  const ModalModel modes(Eigen::Vector2d(10.0, 40.0), {"a", "b"},
                         (Matrix(2, 2) << 1.0, 0.0, 0.5, 0.7).finished());
  const StateSpace sys = modal_state_space(modes, {parse_input_spec("f=b")},
                                           {parse_output_spec("y=a")}, ModalDamping::uniform(0.01))
                             .sys;
  const StateSpace kept = without_unseen_modes(sys, modes.modes());
  EXPECT_EQ(kept.nx(), 2);
  EXPECT_LT(response_difference(kept, sys, logspace_frequencies(1.0, 100.0, 40)), kSameResponse);
  EXPECT_EQ(without_unseen_modes(kept, 1).nx(), 2);  // nothing more to remove
}

// The identify: stage. Oracle: the case model itself is the measured structure — the thesis
// cantilever's first three modes (Table 3.2's modal table, ζ = 0.02), driven at rot_L6 by
// seeded white noise (mt19937 seed 3) and read at tip_disp and rot_L6 without noise. A zoh
// record of a continuous model is the exact record of its zoh discretization, so N4SID of
// order 6 returns the model's poles to the rounding of the subspace algebra (issue 22:
// noise-free, 1e-8 relative) and the shapes at the two sensors with MAC 1.
class IdentifyStage : public ::testing::Test {
 protected:
  static constexpr double kTs = 0.002;            // 500 Hz, 3.5× the third mode (142.9 Hz)
  static constexpr Eigen::Index kSamples = 4000;  // 8 s, 65 periods of the first mode
  static constexpr double kNoiseFree = 1e-8;      // issue 22's tolerance for noise-free records
  static constexpr double kSameShape = 1e-8;  // 1 − MAC of the same shape, to the same rounding
  // A noise-free record leaves the orders above 6 without information (SLICOT fits rounding), so
  // the stabilization diagram reads noisy.csv: the outputs (RMS ~1e-3) with a seeded uniform
  // floor of ±1e-9, 1e-6 of their RMS, which moves the modes by about as much.
  static constexpr double kNoiseFloor = 1e-9;
  static constexpr double kFloorTol = 1e-6;

  std::string model_text() const {
    return fmt::format(
        "model:\n  source: {}/cantilever_modes.csv\n  modes: 3\n  zeta: 0.02\n  inputs: "
        "[u=rot_L6]\n  outputs: [y=tip_disp, r=rot_L6]\n",
        cantilever_dir());
  }

  // record.csv: t, u, y, r of kSamples samples of the case model; noisy.csv: the same with the
  // noise floor on y and r.
  void SetUp() override {
    const StudyModel model =
        model_stage(parse_case(model_text(), (dir / "case.yaml").string()).model);
    std::mt19937 rng(3);
    std::normal_distribution<double> normal;
    const Matrix u = Matrix::NullaryExpr(kSamples, 1, [&] { return normal(rng); });
    const Vector t = Vector::LinSpaced(kSamples, 0.0, kTs * double(kSamples - 1));
    const SimulationResult y = lsim(model.full.sys, u, t);
    Matrix columns(kSamples, 3);
    columns << u, y.y;
    write_csv(dir / "record.csv", {"t", "u", "y", "r"},
              (Matrix(kSamples, 4) << t, columns).finished());
    std::mt19937 floor_rng(5);
    std::uniform_real_distribution<double> noise(-kNoiseFloor, kNoiseFloor);
    columns.rightCols(2) += Matrix::NullaryExpr(kSamples, 2, [&] { return noise(floor_rng); });
    write_csv(dir / "noisy.csv", {"t", "u", "y", "r"},
              (Matrix(kSamples, 4) << t, columns).finished());
    truth = model.modes.frequencies_hz();
    discrete = c2d(model.full.sys, kTs);
  }

  StudyResult run(const std::string& identify) const {
    return run_study(parse_case(model_text() + identify, (dir / "case.yaml").string()));
  }

  // The three identified modes are the case model's (frequency, ζ = 0.02, MAC at the sensors),
  // noise-free.
  void expect_the_case_modes(const StudyIdentification& id) const {
    ASSERT_EQ(id.modes.size(), 3u);
    ASSERT_EQ(id.pairs.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      SCOPED_TRACE(k);
      EXPECT_NEAR(id.modes[k].frequency_hz, truth(Eigen::Index(k)),
                  kNoiseFree * truth(Eigen::Index(k)));
      EXPECT_NEAR(id.modes[k].damping, 0.02, kNoiseFree);
      EXPECT_GT(id.pairs[k].mac, 1.0 - kSameShape);
    }
  }

  quell::testing::TempDir dir;
  Vector truth;  // Hz
  StateSpace discrete = StateSpace::gain(Matrix::Zero(1, 1));
};

TEST_F(IdentifyStage, NoiseFreeRecordsGiveTheCaseModelsModesWithMacOne) {
  const StudyResult r =
      run("identify:\n  data: record.csv\n  inputs: [u]\n  outputs: [y, r]\n  order: 6\n"
          "  orders: [2, 12]\n");
  ASSERT_TRUE(r.identification);
  const StudyIdentification& id = *r.identification;
  EXPECT_DOUBLE_EQ(id.Ts, kTs);
  EXPECT_EQ(id.samples, kSamples);
  EXPECT_EQ(id.identified.order, 6);
  ASSERT_EQ(id.modes.size(), 3u);
  ASSERT_EQ(id.model_modes, (std::vector<Eigen::Index>{0, 1, 2}));
  ASSERT_EQ(id.pairs.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(id.modes[k].frequency_hz, truth(Eigen::Index(k)),
                kNoiseFree * truth(Eigen::Index(k)));
    EXPECT_NEAR(id.modes[k].damping, 0.02, kNoiseFree);
    EXPECT_DOUBLE_EQ(id.model_damping(Eigen::Index(k)), 0.02);
    EXPECT_EQ(id.pairs[k].model, Eigen::Index(k));
    EXPECT_LT(std::abs(id.pairs[k].frequency_error), kNoiseFree);
    EXPECT_GT(id.pairs[k].mac, 1.0 - kSameShape);
  }
  // The identified model's frequency responses are the zoh model's (the true one), at tip_disp
  // and at rot_L6: one pair per output of the one input.
  const FrequencyResponse exact = freqresp(discrete, 2.0 * std::numbers::pi * id.f_hz);
  ASSERT_GT(id.f_hz.size(), 100);
  ASSERT_EQ(id.frf.size(), 2u);
  for (Eigen::Index i = 0; i < 2; ++i) {
    EXPECT_EQ(id.frf[std::size_t(i)].input, "u");
    EXPECT_EQ(id.frf[std::size_t(i)].output, i == 0 ? "y" : "r");
    for (Eigen::Index k = 0; k < id.f_hz.size(); ++k) {
      const double h = std::abs(exact.response[std::size_t(k)](i, 0));
      ASSERT_NEAR(id.frf[std::size_t(i)].identified(k), h, 1e-6 * h) << id.f_hz(k) << " Hz";
    }
  }
}

// Oracle: the stabilization diagram over orders 2..12 of the record with the noise floor selects
// the case model's three modes (stable from order 6 on), each within the floor's 1e-6.
TEST_F(IdentifyStage, StabilizationDiagramSelectsTheCaseModelsModes) {
  const StudyResult r =
      run("identify:\n  data: noisy.csv\n  inputs: [u]\n  outputs: [y, r]\n  order: 6\n"
          "  orders: [2, 12]\n");
  ASSERT_TRUE(r.identification);
  const std::vector<SelectedMode>& selected = r.identification->diagram.selected;
  ASSERT_EQ(selected.size(), 3u);
  for (Eigen::Index k = 0; k < 3; ++k) {
    EXPECT_NEAR(selected[std::size_t(k)].mode.frequency_hz, truth(k), kFloorTol * truth(k)) << k;
    EXPECT_NEAR(selected[std::size_t(k)].mode.damping, 0.02, kFloorTol) << k;
  }
}

// Oracle: method vf on the exact frequency response of the zoh model (the table quell
// tfestimate would give without noise: f, y_re, y_im, r_re, r_im at 400 frequencies up to the
// Nyquist frequency) fits the case model's three modes (issue 22's noise-free 1e-8, as
// test_vector_fitting), with no stabilization diagram and MAC 1 at the two sensors.
TEST_F(IdentifyStage, VectorFittingOfAnExactFrequencyResponseTable) {
  const Vector f = Vector::LinSpaced(400, 1.0, 249.0);
  const FrequencyResponse h = freqresp(discrete, 2.0 * std::numbers::pi * f);
  Matrix table(f.size(), 5);
  for (Eigen::Index k = 0; k < f.size(); ++k) {
    const ComplexMatrix& g = h.response[std::size_t(k)];
    table.row(k) << f(k), g(0, 0).real(), g(0, 0).imag(), g(1, 0).real(), g(1, 0).imag();
  }
  write_csv(dir / "frf.csv", {"f", "y_re", "y_im", "r_re", "r_im"}, table);
  const StudyResult r =
      run("identify:\n  method: vf\n  frf: frf.csv\n  fs: 500\n  outputs: [y, r]\n  order: 6\n");
  ASSERT_TRUE(r.identification);
  const StudyIdentification& id = *r.identification;
  EXPECT_TRUE(id.diagram.orders.empty());
  EXPECT_DOUBLE_EQ(id.Ts, kTs);
  expect_the_case_modes(id);
}

// Oracle: method era on the exact impulse response of the zoh model (h_0 = D, h_k = C A^{k−1} B,
// 300 samples at tip_disp and rot_L6, the record a hammer test gives without noise) realizes the
// case model's three modes (ERA is exact to rounding for noise-free parameters: 1e-8).
TEST_F(IdentifyStage, EraOfAnExactImpulseResponseRecord) {
  constexpr Eigen::Index kPulses = 300;
  Matrix rows(kPulses, 3);
  Vector x = discrete.B().col(0);
  rows.row(0) << 0.0, discrete.D().col(0).transpose();
  for (Eigen::Index k = 1; k < kPulses; ++k) {
    rows.row(k) << kTs * double(k), (discrete.C() * x).transpose();
    x = discrete.A() * x;
  }
  write_csv(dir / "impulse.csv", {"t", "y", "r"}, rows);
  const StudyResult r =
      run("identify:\n  method: era\n  data: impulse.csv\n  outputs: [y, r]\n  order: 6\n");
  ASSERT_TRUE(r.identification);
  const StudyIdentification& id = *r.identification;
  EXPECT_EQ(id.identified.order, 6);
  expect_the_case_modes(id);
  // Its stabilization diagram over the default orders 2..20 selects the same three modes, to
  // ERA's 1e-8 of noise-free parameters.
  ASSERT_EQ(id.diagram.orders.size(), 19u);
  ASSERT_EQ(id.diagram.selected.size(), 3u);
  for (Eigen::Index k = 0; k < 3; ++k) {
    EXPECT_NEAR(id.diagram.selected[std::size_t(k)].mode.frequency_hz, truth(k), 1e-8 * truth(k))
        << k;
    EXPECT_NEAR(id.diagram.selected[std::size_t(k)].mode.damping, 0.02, 1e-8) << k;
  }
}

// Oracle: the messages of bad input — a record too short for the order (n4sid's), a column the
// record lacks (named with the field), an output the case model lacks (at its line and column).
TEST_F(IdentifyStage, BadInputIsOneMessageNamingIt) {
  EXPECT_THAT(file_error([&] {
                run("identify:\n  data: record.csv\n  inputs: [u]\n  outputs: [y, nope]\n  "
                    "model_outputs: [y, r]\n");
              }),
              HasSubstr("identification of the measured records: " + (dir / "record.csv").string() +
                        ": identify.outputs names 'nope', which is not a column (the columns "
                        "are: t, u, y, r)"));
  EXPECT_THAT(
      file_error([&] { run("identify:\n  data: record.csv\n  inputs: [u]\n  outputs: [y, q]\n"); }),
      HasSubstr("case.yaml:10:16: identify.model_outputs: 'q' is not an output of the model"));
  const Vector t = Vector::LinSpaced(40, 0.0, 39 * kTs);
  Matrix rows = Matrix::Random(40, 4);
  rows.col(0) = t;
  write_csv(dir / "short.csv", {"t", "u", "y", "r"}, rows);
  EXPECT_THAT(file_error([&] {
                run("identify:\n  data: short.csv\n  inputs: [u]\n  outputs: [y, r]\n  order: 6\n");
              }),
              HasSubstr("larger than the data allow"));
}

}  // namespace
}  // namespace quell::study
