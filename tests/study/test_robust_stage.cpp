// The robust stage of a study (quell::study::robust_stage) on the thesis cantilever (20 modes,
// ζ = 0.02, its LQG design of examples/cantilever/case.yaml) under a tip mass and mode 1's
// stiffness. Oracle, an independent path: the RMS of the tip under the case's disturbance for one
// Monte-Carlo sample equals that of the modal model rebuilt by hand at the sample's values
// (M + m c cᵀ, K₁₁ = k₁, M⁻¹ explicitly; not the LFT) closed with the study's controller and
// simulated by lsim; the distribution over the stable samples; no sample's H∞ above wcgain's
// upper bound. With damping parameters, the stage's margin equals robstab of the LFT built here
// from the definition C = diag(2ζω), pattern 2ω e eᵀ; the case reader's errors name the field.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/second_order_model.hpp"
#include "quell/robust/block_structure.hpp"
#include "quell/signal/rms.hpp"
#include "quell/simulation/time_response.hpp"
#include "quell/study/case_reader.hpp"
#include "quell/study/run_study.hpp"
#include "quell_test/example_paths.hpp"

namespace quell::study {
namespace {

// The two plants are the same system in the same coordinates [q; q̇] (the LFT closed with Δ is
// M(p)⁻¹ by its own elimination): their responses agree to rounding, amplified by the 1000 lsim
// steps of a lightly damped loop.
constexpr double kSamePlant = 1e-8;

std::string case_text(const std::string& parameters) {
  return fmt::format(
      "title: robust stage\nmodel:\n  source: {}/cantilever_modes.csv\n  zeta: 0.02\n  inputs: "
      "[u=rot_L6]\n  outputs: [y=tip_disp]\nreduction:\n  method: matchdc\n  order: 4\n  rigid: "
      "auto\ncontroller:\n  type: lqg\n  control_input: u\n  q_output: 1.0e7\n  r: 1\n  qn: 1\n  "
      "rn: 1.0e-10\ndisturbance:\n  input: u\n  signal: uniform\n  amplitude: 10\n  hold: 0.01\n  "
      "dt: 5.0e-4\n  duration: 0.5\n  seed: 2026\nuncertainty:\n  parameters:\n{}  samples: 20\n"
      "  seed: 7\n",
      testing::example("cantilever").string(), parameters);
}

const std::string kMassAndStiffness =
    "    - {name: m, mass: y, range: [0, 0.05]}\n    - {name: k1, stiffness: 1, percent: 10}\n";

// M q̈ + C q̇ + K q = F u, y = Cd q as [q; q̇], M⁻¹ by LU; inputs [d; u] both on F's column,
// outputs [tip; y] both Cd.
StateSpace rebuilt(const SecondOrderSystem& s, double mass, double k1) {
  const Eigen::Index n = s.n();
  const Matrix c = s.Cd.row(0);
  const Matrix M = Matrix(s.M) + mass * c.transpose() * c;
  Matrix K(s.K);
  K(0, 0) = k1;
  const Eigen::PartialPivLU<Matrix> lu(M);
  Matrix A = Matrix::Zero(2 * n, 2 * n), B = Matrix::Zero(2 * n, 2), C = Matrix::Zero(2, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -lu.solve(K);
  A.bottomRightCorner(n, n) = -lu.solve(Matrix(s.C));
  B.bottomRows(n) = lu.solve(s.F).replicate(1, 2);
  C.leftCols(n) = s.Cd.replicate(2, 1);
  return StateSpace(A, B, C, Matrix::Zero(2, 2));
}

TEST(RobustStage, SampleRmsEqualsTheRebuiltPlantSimulated) {
  const StudySpec spec =
      parse_case(case_text(kMassAndStiffness), testing::example("cantilever/case.yaml").string());
  const StudyResult r = run_study(spec);
  ASSERT_TRUE(r.robust && r.controller);
  const StudyRobust& s = *r.robust;
  ASSERT_TRUE(s.nominal_stable);
  ASSERT_GT(s.monte_carlo.stable_count, 0);
  ASSERT_EQ(s.performance_rms.size(), 20);
  const auto first = std::find(s.monte_carlo.stable.begin(), s.monte_carlo.stable.end(), true);
  const std::size_t k = std::size_t(first - s.monte_carlo.stable.begin());
  const std::vector<double>& values = s.monte_carlo.values[k];
  ASSERT_TRUE(s.worst_case);

  const SecondOrderSystem arm = second_order_model(
      r.model.modes, r.model.specs.inputs, r.model.specs.outputs, ModalDamping::uniform(0.02));
  const StateSpace loop = lft(rebuilt(arm, values[0], values[1]), r.controller->K);  // d → tip
  ASSERT_EQ(stability(loop), Stability::stable);
  const TimeSeries& d = r.controller->disturbance;
  const double direct = rms(lsim(loop, d.values(), d.t()).y.col(0));
  EXPECT_NEAR(s.performance_rms(Eigen::Index(k)), direct, kSamePlant * direct);
  std::cout << "sample " << k << " (m " << values[0] << " kg, k1 " << values[1] << "): tip RMS "
            << s.performance_rms(Eigen::Index(k)) << ", rebuilt " << direct << " (relative "
            << std::abs(s.performance_rms(Eigen::Index(k)) / direct - 1.0) << "); "
            << s.monte_carlo.stable_count << "/20 stable, p50 "
            << s.performance_rms_distribution.median << ", p95 "
            << s.performance_rms_distribution.p95 << ", max " << s.performance_rms_distribution.max
            << "; worst-case gain " << s.worst_case->lower << " (nominal " << s.worst_case->nominal
            << ")\n";

  // The distribution is over the stable samples' values, each of them finite.
  std::vector<double> stable;
  for (Eigen::Index i = 0; i < s.performance_rms.size(); ++i) {
    EXPECT_EQ(std::isfinite(s.performance_rms(i)), bool(s.monte_carlo.stable[std::size_t(i)]));
    if (std::isfinite(s.performance_rms(i))) stable.push_back(s.performance_rms(i));
  }
  EXPECT_EQ(s.performance_rms_distribution.max, *std::max_element(stable.begin(), stable.end()));
  EXPECT_EQ(s.performance_rms_histogram.counts.sum(), double(stable.size()));
  // wcgain's certified upper bound holds over the box: no sample's H∞ norm (d → tip) exceeds it.
  EXPECT_LE(s.monte_carlo.hinf_distribution.max, s.worst_case->upper * (1.0 + 1e-6));
  EXPECT_LE(s.worst_case->nominal, s.worst_case->lower * (1.0 + 1e-6));
}

// The tip mass and the damping ratio of mode 1 (ζ = 0.02 nominal).
TEST(RobustStage, DampingMarginEqualsRobstabOfTheDirectModel) {
  const std::string path = testing::example("cantilever/case.yaml").string();
  const StudySpec spec = parse_case(
      case_text("    - {name: m, mass: y, range: [0, 0.05]}\n    - {name: z1, damping: 1, "
                "range: [0.002, 0.05]}\n"),
      path);
  const StudyResult r = run_study(spec);
  ASSERT_TRUE(r.robust && r.controller);
  ASSERT_TRUE(r.robust->nominal_stable && r.robust->stability);
  EXPECT_NEAR(r.robust->plant.parameters[1].nominal, 0.02, 1e-15);

  const SecondOrderSystem arm = second_order_model(
      r.model.modes, r.model.specs.inputs, r.model.specs.outputs, ModalDamping::uniform(0.02));
  const Matrix c = arm.Cd.row(0);
  std::vector<AffineParameter> parameters{{.parameter = uncertain_range("m", 0.0, 0.0, 0.05),
                                           .target = AffineTarget::mass,
                                           .pattern = c.transpose() * c}};
  const Vector e = Vector::Unit(arm.n(), 0);
  parameters.push_back({.parameter = uncertain_range("z1", 0.02, 0.002, 0.05),
                        .target = AffineTarget::damping,
                        .pattern = 2.0 * std::sqrt(arm.K.coeff(0, 0)) * e * e.transpose()});
  const StateSpace& K = r.controller->K;  // u = K y
  const PhysicalRobustStability direct =
      robstab(uncertain_second_order(arm, parameters), StateSpace(K.A(), K.B(), -K.C(), -K.D()),
              {.mussv = {.mussv = {.seed = spec.uncertainty->seed}, .lower_everywhere = true}});
  const RobustStabilityMargin& stage = r.robust->stability->margin;
  std::cout << "margin " << stage.lower << " .. " << stage.upper << " at "
            << stage.critical_frequency << " rad/s; direct " << direct.margin.lower << " .. "
            << direct.margin.upper << "\n";
  EXPECT_NEAR(stage.lower, direct.margin.lower, 1e-6 * direct.margin.lower);
  if (std::isfinite(direct.margin.upper))
    EXPECT_NEAR(stage.upper, direct.margin.upper, 1e-6 * direct.margin.upper);
  else
    EXPECT_EQ(stage.upper, direct.margin.upper);  // no destabilizing Δ found
  // Skewed ranges (the mass's nominal 0 is its range's end): no certificate in the stage (a
  // certified level search), and a warning that says so.
  EXPECT_FALSE(stage.certified.has_value());
  EXPECT_NE(std::find_if(r.robust->warnings.begin(), r.robust->warnings.end(),
                         [](const std::string& w) {
                           return w.rfind("no margin certified over every frequency", 0) == 0;
                         }),
            r.robust->warnings.end());
  // μ's upper bound at every frequency, mode 1's (where ζ₁ acts) among them.
  ASSERT_EQ(stage.mu.frequency.size(), direct.margin.mu.frequency.size());
  EXPECT_LE((stage.mu.upper - direct.margin.mu.upper).cwiseAbs().maxCoeff(),
            1e-6 * direct.margin.mu.peak_upper);
}

// The 5-DOF arm's robust case (examples/five_dof/case_robust.yaml, 2 samples): its controller
// measures the tip relative to the base, dof3 − dof1. Oracle: the stage's LFT at sampled
// parameters (and both corners) against the arm rebuilt directly, (dof3 − dof1 row)
// (K(p) − ω²M(p) + jωC(p))⁻¹F over the 30 modes with M = I + m φφᵀ (mode 1 kept: no state
// space, no LFT), to 1e-9; the LFT has 58 states (mode 1 removed exactly, with the payload).
TEST(RobustStage, RelativeOutputLftEqualsTheRebuiltArm) {
  const std::string path = testing::example("five_dof/case_robust.yaml").string();
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("samples: 200"), 12, "samples: 2");
  const StudyResult r = run_study(parse_case(text, path));
  ASSERT_TRUE(r.robust && r.controller);
  const UncertainModel& plant = r.robust->plant;
  EXPECT_EQ(plant.P.nx(), 58);
  ASSERT_EQ(plant.parameters.size(), 5u);

  const SecondOrderSystem arm = second_order_model(
      r.model.modes, r.model.specs.inputs, {parse_output_spec("dof3"), parse_output_spec("dof1")},
      ModalDamping::uniform(5e-5));
  const Matrix phi = arm.Cd.row(0), relative = arm.Cd.row(0) - arm.Cd.row(1);
  std::vector<std::vector<double>> samples = usample(plant, 3, 11);
  std::vector<double> lower, upper;
  for (const UncertainParameter& p : plant.parameters) lower.push_back(p.lower);
  for (const UncertainParameter& p : plant.parameters) upper.push_back(p.upper);
  samples.push_back(lower);
  samples.push_back(upper);
  const Vector w = logspace_frequencies(0.1, 1e4, 40);
  for (const std::vector<double>& p : samples) {
    Matrix M = Matrix(arm.M) + p[0] * phi.transpose() * phi, K = Matrix(arm.K), C = Matrix(arm.C);
    K(2, 2) = p[1];
    K(3, 3) = p[2];
    C(2, 2) = 2.0 * p[3] * std::sqrt(arm.K.coeff(2, 2));
    C(3, 3) = 2.0 * p[4] * std::sqrt(arm.K.coeff(3, 3));
    const FrequencyResponse lft_response = freqresp(instantiate(plant, p), w);  // [d; u] → [e; y]
    for (Eigen::Index k = 0; k < w.size(); ++k) {
      const Complex jw(0.0, w(k));
      const ComplexMatrix dynamic =
          K.cast<Complex>() + jw * C.cast<Complex>() + (jw * jw) * M.cast<Complex>();
      const ComplexMatrix direct =
          relative.cast<Complex>() * dynamic.partialPivLu().solve(arm.F.cast<Complex>());
      const ComplexMatrix& g = lft_response.response[std::size_t(k)];
      ASSERT_EQ(g.rows(), 2);
      for (Eigen::Index row = 0; row < 2; ++row)  // e and y: both the relative tip
        EXPECT_LE((g.row(row) - direct).norm(), 1e-9 * direct.norm())
            << "payload " << p[0] << " kg, " << w(k) << " rad/s";
    }
  }
}

// The reader's error names the field and what is wrong.
void expect_case_error(const std::string& parameter, const std::string& message) {
  const std::string path = testing::example("cantilever/case.yaml").string();
  try {
    parse_case(case_text(parameter), path);
    ADD_FAILURE() << "no error for " << parameter;
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(RobustStage, DampingParameterErrorsNameTheField) {
  expect_case_error("    - {name: z1, damping: 1}\n", "z1: give exactly one of range and percent");
  expect_case_error("    - {name: z1, damping: 1, range: [0.05, 0.002]}\n",
                    "uncertainty.parameters.range");
  expect_case_error("    - {name: z1, damping: 1, range: [-0.01, 0.05]}\n",
                    "a damping ratio's range must be >= 0");
  expect_case_error("    - {name: z1, damping: 0, range: [0.002, 0.05]}\n",
                    "uncertainty.parameters.damping");
  expect_case_error("    - {name: z1, damping: 1, stiffness: 1, range: [0.002, 0.05]}\n",
                    "give exactly one of mass");
}

// A mode beyond the model's is the stage's error (the reader does not load the model).
TEST(RobustStage, DampingOfAnUnknownModeNamesIt) {
  const StudySpec spec =
      parse_case(case_text("    - {name: z99, damping: 99, range: [0.002, 0.05]}\n"),
                 testing::example("cantilever/case.yaml").string());
  try {
    run_study(spec);
    ADD_FAILURE() << "no error for mode 99";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("z99: damping of mode 99, but the model has 20 modes"),
              std::string::npos)
        << e.what();
  }
}

// A loop delay of at most 2 ms at the controller's control (the 5-DOF arm's "a loop delay up to
// 2 ms") beside the tip mass. Oracle, the library path: add_loop_delay on the LFT of the modal
// model built here (its only input, the control), robstab with the stage's options.
TEST(RobustStage, DelayMarginEqualsRobstabOfTheLibraryCall) {
  const std::string path = testing::example("cantilever/case.yaml").string();
  const StudySpec spec = parse_case(
      case_text("    - {name: m, mass: y, range: [0, 0.05]}\n    - {name: delay, delay: 2.0e-3}\n"),
      path);
  ASSERT_EQ(spec.uncertainty->delays.size(), 1u);
  const StudyResult r = run_study(spec);
  ASSERT_TRUE(r.robust && r.controller);
  ASSERT_TRUE(r.robust->nominal_stable && r.robust->stability);
  EXPECT_EQ(to_string(r.robust->plant.blocks()), "-1,0;1,1");

  const SecondOrderSystem arm = second_order_model(
      r.model.modes, r.model.specs.inputs, r.model.specs.outputs, ModalDamping::uniform(0.02));
  const Matrix c = arm.Cd.row(0);
  const UncertainModel lft_model =
      uncertain_second_order(arm, {{.parameter = uncertain_range("m", 0.0, 0.0, 0.05),
                                    .target = AffineTarget::mass,
                                    .pattern = c.transpose() * c}});
  const UncertainModel library =
      add_loop_delay(lft_model, {.name = "delay", .max_delay = 2.0e-3, .inputs = {0}});
  const StateSpace& K = r.controller->K;  // u = K y
  const PhysicalRobustStability direct =
      robstab(library, StateSpace(K.A(), K.B(), -K.C(), -K.D()),
              {.mussv = {.mussv = {.seed = spec.uncertainty->seed}, .lower_everywhere = true}});
  const PhysicalRobustStability& stage = *r.robust->stability;
  std::cout << "margin " << stage.margin.lower << " .. " << stage.margin.upper << " at "
            << stage.margin.critical_frequency << " rad/s; direct " << direct.margin.lower << " .. "
            << direct.margin.upper << "; destabilizing m " << stage.destabilizing.at(0)
            << ", delay " << stage.destabilizing.at(1) << " s; axis distance "
            << stage.axis_distance << "\n";
  EXPECT_NEAR(stage.margin.lower, direct.margin.lower, 1e-9 * direct.margin.lower);
  EXPECT_NEAR(stage.margin.upper, direct.margin.upper, 1e-9 * direct.margin.upper);
  // Every Monte-Carlo sample draws a delay in [0, 2 ms], listed after the mass.
  for (const std::vector<double>& values : r.robust->monte_carlo.values) {
    ASSERT_EQ(values.size(), 2u);
    EXPECT_GE(values[1], 0.0);
    EXPECT_LE(values[1], 2.0e-3);
  }
}

TEST(RobustStage, DelayErrorsNameTheField) {
  expect_case_error("    - {name: delay, delay: 0}\n", "uncertainty.parameters.delay");
  expect_case_error("    - {name: delay, delay: -2.0e-3}\n", "uncertainty.parameters.delay");
  expect_case_error("    - {name: delay, delay: .inf}\n", "uncertainty.parameters.delay");
  expect_case_error("    - {name: delay, delay: 2.0e-3, inputs: [d]}\n",
                    "uncertainty.parameters.inputs");
  expect_case_error("    - {name: delay, delay: 2.0e-3, inputs: [d]}\n",
                    "'d' is not a control input of the controller");
  expect_case_error("    - {name: delay, delay: 2.0e-3, range: [0, 1]}\n", "range");
  expect_case_error("    - {name: m, mass: y, range: [0, 0.05]}\n    - {name: m, delay: 2.0e-3}\n",
                    "'m' is named twice");
}

}  // namespace
}  // namespace quell::study
