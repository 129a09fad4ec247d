// End-to-end tests of issue 18, part 2, through the CLI: `lyap` with a non-symmetric Q, the
// Sylvester and the generalized equations (oracle: the residual of the printed X, recomputed
// here), `dss` (oracle: poles of E = diag(1, 0), A = diag(−2, 1) by hand), `hinfsyn --gamma` and
// discrete P, `h2syn` (oracle: the first-order problem's hand-derived optima, as in the control
// tests), `balred` of an unstable plant (its unstable pole kept), `hsv --rigid 0` on a general
// A, and bad input (exit 2, one line naming the file). Issue 18, part 3: `reduce` of an unstable
// plant (its unstable poles kept), `c2d` with a delay per channel (oracle: each channel equals the
// single-delay discretization of its SISO channel with the sum of its two delays, which commute),
// `dss` zeros and Gramian factors (oracles: the zero of the hand-derived model above, and
// Rᵀ R = W of the same run).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "control/first_order_problem.hpp"
#include "quell/io/model_file.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/c2d_delay.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

Matrix matrix_of(const nlohmann::json& rows) {
  Matrix M(std::ssize(rows), std::ssize(rows[0]));
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) M(i, j) = rows[i][j].get<double>();
  return M;
}

using testing::first_order_problem;

TEST_F(CliTest, LyapSolvesANonSymmetricQAndTheSylvesterEquation) {
  file("q.json", R"({"A": [[-1, 2], [0, -3]], "Q": [[1, 4], [-2, 0.5]]})");
  CliResult run = quell("lyap q.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  Matrix A(2, 2), Q(2, 2);
  A << -1, 2, 0, -3;
  Q << 1, 4, -2, 0.5;
  Matrix X = matrix_of(nlohmann::json::parse(run.out)["X"]);
  EXPECT_LT((A * X + X * A.transpose() + Q).norm(), 1e-12);
  file("s.json", R"({"A": [[-1, 2], [0, -3]], "B": [[-2]], "C": [[1], [2]]})");
  run = quell("lyap s.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  X = matrix_of(nlohmann::json::parse(run.out)["X"]);
  const Matrix C = (Matrix(2, 1) << 1, 2).finished();
  EXPECT_LT((A * X + X * Matrix::Constant(1, 1, -2.0) + C).norm(), 1e-12);
  file("e.json", R"({"A": [[-3]], "E": [[2]], "Q": [[6]]})");  // −3·x·2 + 2·x·(−3) + 6 = 0
  run = quell("lyap e.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NEAR(nlohmann::json::parse(run.out)["X"][0][0].get<double>(), 0.5, 1e-12);
  file("bad.json", R"({"A": [[-1, 0], [0, -2]], "B": [[1]], "C": [[1, 2, 3]]})");
  run = quell("lyap bad.json");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("bad.json: lyap: C must be 2x1, got 1x3"));
}

TEST_F(CliTest, DssReportsFiniteAndInfinitePoles) {
  file("d.json", R"({"E": [[1, 0], [0, 0]], "A": [[-2, 0], [0, 1]], "B": [[1], [1]],
                     "C": [[1, 1]]})");
  CliResult run = quell("dss d.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["infinite_poles"], 1);
  EXPECT_NEAR(r["poles"][0][0].get<double>(), -2.0, 1e-12);
  EXPECT_FALSE(r["explicit"].get<bool>());
  // G(s) = 1/(s + 2) − 1 = −(s + 1)/(s + 2): one zero at −1 (AG08BD), no infinite one.
  ASSERT_EQ(r["zeros"].size(), 1u);
  EXPECT_NEAR(r["zeros"][0][0].get<double>(), -1.0, 1e-12);
  EXPECT_EQ(r["infinite_zeros"], 0);
  EXPECT_FALSE(r.contains("Rc"));
  run = quell("dss d.json -o x.json");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("d.json: E is singular"));
  file("i.json", R"({"E": [[2, 0], [0, 4]], "A": [[-2, 0], [0, -4]], "B": [[2], [4]],
                     "C": [[1, 1]]})");
  run = quell("dss i.json --json -o x.json");
  ASSERT_EQ(run.status, 0) << run.err;
  r = nlohmann::json::parse(run.out);
  // The explicit model is x' = −x + u twice: Wc = 1/2 everywhere.
  EXPECT_NEAR(r["Wc"][0][1].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(read_model(dir_ / "x.json").A()(1, 1), -1.0, 1e-15);
}

TEST_F(CliTest, HinfsynFixedGammaAndDiscreteAndH2syn) {
  write_model(first_order_problem(1.0), dir_ / "P.json");
  CliResult run = quell("hinfsyn P.json --nmeas 1 --ncon 1 --gamma 3 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["iterations"], 1);
  EXPECT_LE(r["closed_loop_hinf"].get<double>(), 3.0 * (1 + 1e-6));
  run = quell("hinfsyn P.json --nmeas 1 --ncon 1 --gamma-min 15 --gamma-max 15 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  run = quell("hinfsyn P.json --nmeas 1 --ncon 1 --gamma 2");  // below 1 + √3
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("gamma = 2 is not achievable"));
  write_model(c2d(first_order_problem(1.0), 0.1, {.method = Discretization::tustin}),
              dir_ / "Pd.json");
  run = quell("hinfsyn Pd.json --nmeas 1 --ncon 1 --gamma-tol 1e-4 --json -o Kd.json");
  ASSERT_EQ(run.status, 0) << run.err;
  r = nlohmann::json::parse(run.out);
  EXPECT_NEAR(r["gamma"].get<double>(), 1.0 + std::sqrt(3.0), 1e-3);
  EXPECT_DOUBLE_EQ(read_model(dir_ / "Kd.json").Ts(), 0.1);
  run = quell("h2syn P.json --nmeas 1 --ncon 1 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const double X = 1.0 + std::sqrt(2.0);
  EXPECT_NEAR(nlohmann::json::parse(run.out)["closed_loop_h2"].get<double>(),
              std::sqrt(X + X * X * X), 1e-9);
}

TEST_F(CliTest, BalredKeepsTheUnstablePoleAndHsvRigidZeroOnAGeneralA) {
  Matrix A(3, 3);
  A << -1.0, 0.5, 0.0, 0.0, -10.0, 0.0, 0.0, 0.0, 2.0;  // upper triangular: poles −1, −10, 2
  const StateSpace G(A, Matrix::Ones(3, 1), Matrix::Ones(1, 3));
  write_model(G, dir_ / "G.json");
  CliResult run = quell("balred G.json --order 2 --method truncate --json -o R.json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["unstable_states"], 1);
  bool kept = false;
  const ComplexVector reduced_poles =
      Eigen::EigenSolver<Matrix>(read_model(dir_ / "R.json").A()).eigenvalues();
  for (const Complex& p : reduced_poles) kept = kept || std::abs(p - 2.0) < 1e-12;
  EXPECT_TRUE(kept);
  Matrix As(3, 3);  // stable, not block diagonal (no modal structure)
  As << -1.0, 0.5, 0.2, 0.0, -10.0, 0.3, 0.0, 0.0, -5.0;
  write_model(StateSpace(As, Matrix::Ones(3, 1), Matrix::Ones(1, 3)), dir_ / "S.json");
  run = quell("hsv S.json --rigid 0 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["hsv"].size(), 3u);
  EXPECT_EQ(nlohmann::json::parse(run.out)["rigid"], 0);
}

// The unit-step response y_i[k] of input j of a discrete model, from x = 0.
Vector step_channel(const StateSpace& sys, Eigen::Index i, Eigen::Index j, Eigen::Index samples) {
  Vector x = Vector::Zero(sys.nx()), y(samples);
  for (Eigen::Index k = 0; k < samples; ++k) {
    y(k) = (sys.C().row(i) * x)(0) + sys.D()(i, j);
    x = sys.A() * x + sys.B().col(j);
  }
  return y;
}

TEST_F(CliTest, ReduceKeepsTheUnstablePolesOfAModalPlant) {
  // Modal A: an unstable pole at 3, the pair 0.1 ± 2j, and stable modes at 1, 10 and 30 rad/s.
  Matrix A = Matrix::Zero(9, 9);
  A(0, 0) = 3.0;
  A.block(1, 1, 2, 2) << 0.0, 1.0, -4.01, 0.2;
  A.block(3, 3, 2, 2) << 0.0, 1.0, -1.0, -0.2;
  A.block(5, 5, 2, 2) << 0.0, 1.0, -100.0, -2.0;
  A.block(7, 7, 2, 2) << 0.0, 1.0, -900.0, -6.0;
  const StateSpace G(A, Matrix::Ones(9, 1), Matrix::Ones(1, 9));
  write_model(G, dir_ / "G.json");
  CliResult run = quell("reduce G.json --method matchdc --order 5 --json -o R.json");
  ASSERT_EQ(run.status, 0) << run.err;
  const ComplexVector reduced =
      Eigen::EigenSolver<Matrix>(read_model(dir_ / "R.json").A()).eigenvalues();
  for (const Complex expected : {Complex(3.0, 0.0), Complex(0.1, 2.0), Complex(0.1, -2.0)})
    EXPECT_LT((reduced.array() - expected).abs().minCoeff(), 1e-12) << expected;
  EXPECT_EQ(reduced.size(), 5);
}

TEST_F(CliTest, C2dDelaysPerChannel) {
  Matrix A(2, 2), B(2, 2), C(2, 2);
  A << -1.0, 2.0, -2.0, -1.0;
  B << 1.0, 0.0, 0.5, 1.0;
  C << 1.0, 0.0, 0.3, 1.0;
  const StateSpace G(A, B, C, Matrix::Constant(2, 2, 0.1));
  write_model(G, dir_ / "G.json");
  CliResult run =
      quell("c2d G.json --ts 0.1 --input-delay 0.03,0.25 --output-delay 0.12,0 -o Gd.json");
  ASSERT_EQ(run.status, 0) << run.err;
  const StateSpace Gd = read_model(dir_ / "Gd.json");
  const double in[] = {0.03, 0.25}, out[] = {0.12, 0.0};
  constexpr double kSameExponentials = 1e-13;  // the same e^{At} blocks, summed differently
  for (Eigen::Index i = 0; i < 2; ++i)
    for (Eigen::Index j = 0; j < 2; ++j) {
      const StateSpace Gij(A, B.col(j), C.row(i), G.D().block(i, j, 1, 1));
      const StateSpace single = c2d_delayed(Gij, 0.1, {.input_delay = in[j] + out[i]});
      EXPECT_LT((step_channel(Gd, i, j, 20) - step_channel(single, 0, 0, 20)).cwiseAbs().maxCoeff(),
                kSameExponentials)
          << i << j;
    }
  run = quell("c2d G.json --ts 0.1 --input-delay 0.1,0.2,0.3 -o Gd.json");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("the input delays must have one entry per input (2), got 3"));
}

TEST_F(CliTest, DssGramianFactors) {
  file("i.json", R"({"E": [[2, 0.5], [0, 4]], "A": [[-2, 1], [0, -4]], "B": [[2], [4]],
                     "C": [[1, 1]]})");
  const CliResult run = quell("dss i.json --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  for (const char* pair : {"c", "o"}) {
    const Matrix W = matrix_of(r[std::string("W") + pair]);
    const Matrix R = matrix_of(r[std::string("R") + pair]);
    EXPECT_TRUE(R.isUpperTriangular(0.0)) << pair;
    EXPECT_LT((R.transpose() * R - W).norm(), 1e-12 * W.norm()) << pair;
  }
}

}  // namespace
}  // namespace quell
