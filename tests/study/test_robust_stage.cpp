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
#include <iostream>

#include "quell/analysis/poles.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/modal/second_order_model.hpp"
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
  ASSERT_TRUE(s.centre_stable);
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
  ASSERT_TRUE(r.robust->centre_stable && r.robust->stability);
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
              {.mussv = {.mussv = {.seed = spec.uncertainty->seed}, .lower_everywhere = true},
               .certify = true});
  const RobustStabilityMargin& stage = r.robust->stability->margin;
  std::cout << "margin " << stage.lower << " .. " << stage.upper << " at "
            << stage.critical_frequency << " rad/s; direct " << direct.margin.lower << " .. "
            << direct.margin.upper << "\n";
  EXPECT_NEAR(stage.lower, direct.margin.lower, 1e-6 * direct.margin.lower);
  EXPECT_NEAR(stage.upper, direct.margin.upper, 1e-6 * direct.margin.upper);
  // The margin certified over every frequency, beside the grid's and below the destabilizing
  // perturbation's size.
  ASSERT_TRUE(stage.certified && direct.margin.certified);
  EXPECT_NEAR(stage.certified->lower, direct.margin.certified->lower,
              1e-6 * direct.margin.certified->lower);
  EXPECT_LE(stage.certified->lower, stage.upper);
  // μ's upper bound at every frequency, mode 1's (where ζ₁ acts) among them.
  ASSERT_EQ(stage.mu.frequency.size(), direct.margin.mu.frequency.size());
  EXPECT_LE((stage.mu.upper - direct.margin.mu.upper).cwiseAbs().maxCoeff(),
            1e-6 * direct.margin.mu.peak_upper);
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

}  // namespace
}  // namespace quell::study
