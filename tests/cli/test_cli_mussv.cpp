// End-to-end tests of `quell mussv` and `quell robstab`: μ bounds of matrices and models whose
// μ is known in closed form, a stability margin known in closed form, and bad input as one line
// on stderr with exit status 2.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "one_line_errors.hpp"
#include "quell/io/model_file.hpp"
#include "quell/linalg/types.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "robust/series_spring_chain.hpp"

namespace quell {
namespace {

// The CLI prints the library's bounds; these are the library tests' tolerances (AB13MD's
// threshold, the power iteration's rounding).
constexpr double kUpperTolerance = 1e-5;
constexpr double kLowerTolerance = 1e-9;

// Oracle, by hand: M = [0 4; 1 0] with two complex scalars, det(I − MΔ) = 1 − 4δ₁δ₂: μ = 2.
TEST_F(CliTest, MussvOfAHandWorkedMatrix) {
  file("M.json", R"({"re": [[0, 4], [1, 0]]})");
  const CliResult run = quell("mussv M.json --blocks '1,1;1,1' --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_NEAR(r["upper"].get<double>(), 2.0, 2.0 * kUpperTolerance);
  EXPECT_NEAR(r["lower"].get<double>(), 2.0, 2.0 * kLowerTolerance);
  EXPECT_EQ(r["method"], "ab13md");
  EXPECT_EQ(r["delta"]["re"].size(), 2u);
}

// Oracle: one full complex block, μ = σ̄(M) (here of a complex 2×2 given as re and im).
TEST_F(CliTest, MussvOfOneFullBlockIsTheNorm) {
  file("M.json", R"({"re": [[1, 2], [3, -1]], "im": [[0.5, 0], [-2, 1]]})");
  ComplexMatrix M(2, 2);
  M << Complex(1, 0.5), Complex(2, 0), Complex(3, -2), Complex(-1, 1);
  const double norm = Eigen::JacobiSVD<ComplexMatrix>(M).singularValues()(0);
  const CliResult run = quell("mussv M.json --blocks 2,2 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_NEAR(r["upper"].get<double>() / norm, 1.0, kUpperTolerance);
  EXPECT_NEAR(r["lower"].get<double>() / norm, 1.0, kLowerTolerance);
}

// Oracle: M(s) = diag(g₁, g₂) with two complex scalars, μ = max|gᵢ(jω)|, peaking at the
// resonance of g₂ = 30/(s² + s + 100): 30/(2ζ√(1 − ζ²)ω²) with ζ = 0.05, ω = 10.
TEST_F(CliTest, MussvOfAModelPeaksAtTheResonance) {
  Matrix A = Matrix::Zero(4, 4), B = Matrix::Zero(4, 2), C = Matrix::Zero(2, 4);
  A << 0, 1, 0, 0, -9, -0.3, 0, 0, 0, 0, 0, 1, 0, 0, -100, -1;
  B(1, 0) = B(3, 1) = 1.0;
  C(0, 0) = 2.0;
  C(1, 2) = 30.0;
  write_model(StateSpace(A, B, C, Matrix::Zero(2, 2)), dir_ / "M.mat");
  const CliResult run = quell("mussv M.mat --blocks '1,1;1,1' --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const double zeta = 0.05, peak = 30.0 / (2.0 * zeta * std::sqrt(1 - zeta * zeta) * 100.0);
  constexpr double kRefinedPeak = 1e-5;  // golden section to 1e-4·ω on a peak of width ζω
  EXPECT_NEAR(r["upper"].get<double>() / peak, 1.0, kRefinedPeak);
  EXPECT_NEAR(r["lower"].get<double>() / peak, 1.0, kRefinedPeak);
  EXPECT_NEAR(r["peak_frequency"].get<double>() / (10.0 * std::sqrt(1 - 2 * zeta * zeta)), 1.0,
              1e-3);
  EXPECT_EQ(r["w"].size(), r["mu_upper"].size());
}

// Oracle: the series-spring divergence of tests/robust/test_robstab.cpp (chain ground–k₀–m–200–
// m–150–m, u = 20·x₂): stable for k₀ > 1/(1/20 − 1/200 − 1/150) = 26.087, margin (100 −
// 26.087)/50 for k₀ ∈ [50, 150]; the loop M–δ written as a model and analysed by the CLI.
TEST_F(CliTest, RobstabOfASeriesSpringLoop) {
  const UncertainModel plant = uncertain_second_order(
      testing::series_spring_chain(100.0), {spring(uncertain_range("k0", 100, 50, 150), 0, -1, 3)});
  write_model(lft(plant.P, StateSpace::gain(Matrix::Constant(1, 1, 20.0))), dir_ / "loop.mat");
  const CliResult run = quell("robstab loop.mat --blocks -1,0 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const double exact = (100.0 - testing::series_spring_critical_k0(20.0)) / 50.0;
  constexpr double kMargin = 1e-6;  // the exact μ at ω = 0 (a real 1×1 M(0))
  EXPECT_NEAR(r["upper"].get<double>() / exact, 1.0, kMargin);
  EXPECT_LE(r["lower"].get<double>(), exact * (1 + kMargin));
  EXPECT_EQ(r["critical_frequency"].get<double>(), 0.0);
}

TEST_F(CliTest, MussvBadInputIsOneLineAndExitTwo) {
  file("M.json", R"({"re": [[0, 4], [1, 0]]})");
  file("N.json", R"({"x": 1})");
  expect_one_line_errors(
      {
          {"mussv M.json --blocks '1,1;2,0'",
           "M.json: M is 2x2 but the block structure '1,1;2,0' needs 3x3"},
          {"mussv M.json --blocks '1,x'", "block structure '1,x': row 1 is '1,x'"},
          {"mussv N.json --blocks 1,1", "N.json: missing variable 'A'"},
          {"robstab M.json --blocks 1,1", "M.json: missing variable 'A'"},
      },
      [this](const std::string& args) { return quell(args); });
}

}  // namespace
}  // namespace quell
