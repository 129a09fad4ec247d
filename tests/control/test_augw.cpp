// Tests of quell::augw / diagonal_weight. Oracle (second method): the generalized plant's
// transfer matrix at a few frequencies (its resolvent) against the mixed-sensitivity formulas
// assembled here from freqresp of G, Ws, Wu, Wt evaluated separately (tracking form: P = [Ws, −Ws
// G; 0, Wu; 0, Wt G; I, −G]; disturbance form: P = [Ws Gd, Ws Gu; 0, Wu; Wt Gd, Wt Gu; Gd + σI,
// Gu]).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "matrix_compare.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/control/augw.hpp"
#include "quell/control/makeweight.hpp"

namespace quell {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Both sides are O(n²) Hessenberg evaluations of well-conditioned models: rounding only.
constexpr double kResponseTolerance = 1e-11;

StateSpace random_plant(Eigen::Index n, Eigen::Index m, Eigen::Index p, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  auto random = [&](Eigen::Index r, Eigen::Index c) {
    return Matrix(Matrix::NullaryExpr(r, c, [&] { return normal(rng); }));
  };
  const Matrix A = random(n, n) - 4.0 * Matrix::Identity(n, n);
  return StateSpace(A, random(n, m), random(p, n), random(p, m));
}

// The components G, Ws, Wu, Wt through quell::freqresp.
ComplexMatrix at(const StateSpace& sys, double w) {
  return freqresp(sys, Vector::Constant(1, w)).response.front();
}

// The generalized plant by its definition D + C(jωI − A)⁻¹B (dense LU), independent of freqresp
// (which this plant's block-triangular A once tripped up: tests/analysis/test_freqresp.cpp).
ComplexMatrix resolvent_at(const StateSpace& sys, double w) {
  const Eigen::Index n = sys.nx();
  const ComplexMatrix sI_A =
      Complex(0.0, w) * ComplexMatrix::Identity(n, n) - sys.A().cast<Complex>();
  return sys.D().cast<Complex>() +
         sys.C().cast<Complex>() * sI_A.partialPivLu().solve(sys.B().cast<Complex>());
}

ComplexMatrix stack(std::initializer_list<ComplexMatrix> blocks) {
  Eigen::Index rows = 0;
  for (const ComplexMatrix& b : blocks) rows += b.rows();
  ComplexMatrix out(rows, blocks.begin()->cols());
  Eigen::Index r = 0;
  for (const ComplexMatrix& b : blocks) {
    out.middleRows(r, b.rows()) = b;
    r += b.rows();
  }
  return out;
}

ComplexMatrix side(const ComplexMatrix& left, const ComplexMatrix& right) {
  ComplexMatrix out(left.rows(), left.cols() + right.cols());
  out << left, right;
  return out;
}

::testing::AssertionResult complex_near(const ComplexMatrix& a, const ComplexMatrix& b,
                                        double tol) {
  ::testing::AssertionResult re = testing::matrices_near(a.real(), b.real(), tol);
  if (!re) return re;
  return testing::matrices_near(a.imag(), b.imag(), tol);
}

const std::vector<double> kFrequencies{0.0, 0.7, 3.0, 40.0};

// Oracle: the tracking-form formulas (MATLAB augw) from separate frequency responses, with a SISO
// Ws expanded on the diagonal, a MIMO static Wu and a SISO Wt.
TEST(Augw, TrackingFormMatchesTheFormulas) {
  const StateSpace G = random_plant(3, 2, 2, 11);
  const StateSpace Ws = makeweight(100.0, 5.0, 0.5);
  Matrix wu(2, 2);
  wu << 0.1, 0.02, 0.0, 0.3;
  const StateSpace Wu = StateSpace::gain(wu);
  const StateSpace Wt = makeweight(0.5, 20.0, 10.0);
  const StateSpace P = augw(G, Ws, Wu, Wt);
  ASSERT_EQ(P.nu(), 4);
  ASSERT_EQ(P.ny(), 8);
  ASSERT_EQ(P.nx(), 3 + 2 + 0 + 2);
  const StateSpace Ws2 = diagonal_weight({Ws, Ws}), Wt2 = diagonal_weight({Wt, Wt});
  for (const double w : kFrequencies) {
    const ComplexMatrix g = at(G, w), s = at(Ws2, w), u = at(Wu, w), t = at(Wt2, w);
    const ComplexMatrix I = ComplexMatrix::Identity(2, 2), Z = ComplexMatrix::Zero(2, 2);
    const ComplexMatrix expected =
        stack({side(s, -s * g), side(Z, u), side(Z, t * g), side(I, -g)});
    EXPECT_TRUE(complex_near(resolvent_at(P, w), expected, kResponseTolerance)) << "w = " << w;
  }
  EXPECT_THAT(P.input_names(), ElementsAre("r_y1", "r_y2", "u1", "u2"));
  EXPECT_THAT(P.output_names(),
              ElementsAre("zs1", "zs2", "zu1", "zu2", "zt1", "zt2", "e_y1", "e_y2"));
  EXPECT_THAT(P.input_group("control"), ElementsAre(2, 3));
  EXPECT_THAT(P.input_group("reference"), ElementsAre(0, 1));
}

// Oracle: the disturbance-form formulas with G's "disturbance" group, sensor noise and no Wt.
TEST(Augw, DisturbanceFormMatchesTheFormulas) {
  const StateSpace G = random_plant(4, 3, 1, 12)
                           .with_input_names({"force", "tau1", "tau2"})
                           .with_output_names({"tip"})
                           .with_input_groups({{"disturbance", {1}}, {"control", {0, 2}}});
  const StateSpace Ws = makeweight(1e3, 2.0, 0.1, 2);
  const StateSpace Wu = makeweight(0.01, 100.0, 10.0);
  const double noise = 1e-3;
  const StateSpace P = augw(G, Ws, Wu, std::nullopt, {.sensor_noise = noise});
  ASSERT_EQ(P.nu(), 1 + 1 + 2);
  ASSERT_EQ(P.ny(), 1 + 2 + 1);
  const StateSpace Wu2 = diagonal_weight({Wu, Wu});
  for (const double w : kFrequencies) {
    const ComplexMatrix g = at(G, w), s = at(Ws, w), u = at(Wu2, w);
    const ComplexMatrix gd = g.col(1), gu = side(g.col(0), g.col(2));
    const ComplexMatrix n = ComplexMatrix::Constant(1, 1, noise);
    const ComplexMatrix z21 = ComplexMatrix::Zero(2, 1), z11 = ComplexMatrix::Zero(1, 1);
    const ComplexMatrix expected =
        stack({side(side(s * gd, z11), s * gu), side(side(z21, z21), u), side(side(gd, n), gu)});
    EXPECT_TRUE(complex_near(resolvent_at(P, w), expected, kResponseTolerance)) << "w = " << w;
  }
  EXPECT_THAT(P.input_names(), ElementsAre("tau1", "n_tip", "force", "tau2"));
  EXPECT_THAT(P.output_names(), ElementsAre("zs1", "zu1", "zu2", "tip"));
  EXPECT_THAT(P.input_group("disturbance"), ElementsAre(0));
  EXPECT_THAT(P.input_group("noise"), ElementsAre(1));
  EXPECT_THAT(P.input_group("control"), ElementsAre(2, 3));
}

// Oracle: the option names the disturbance inputs; empty weights (MATLAB's []) drop their z.
TEST(Augw, DisturbanceOptionAndEmptyWeights) {
  const StateSpace G = random_plant(2, 2, 1, 13);
  const StateSpace P =
      augw(G, std::nullopt, weight_gain(0.1), std::nullopt, {.disturbance_inputs = {0}});
  EXPECT_EQ(P.nx(), 2);
  EXPECT_THAT(P.output_names(), ElementsAre("zu1", "y1"));
  EXPECT_THAT(P.input_names(), ElementsAre("u1", "u2"));
  EXPECT_TRUE(complex_near(resolvent_at(P, 1.5).bottomRows(1), at(G, 1.5), kResponseTolerance));
}

TEST(Augw, RejectsBadInput) {
  const StateSpace G = random_plant(2, 2, 2, 14);
  try {
    augw(G, StateSpace::gain(Matrix::Identity(3, 3)), std::nullopt, std::nullopt);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("Ws must have 2 inputs"));
  }
  EXPECT_THROW(augw(G, std::nullopt, std::nullopt, std::nullopt), InvalidArgument);
  EXPECT_THROW(
      augw(G, weight_gain(1.0), std::nullopt, std::nullopt, {.disturbance_inputs = {0, 1}}),
      InvalidArgument);  // no control left
  EXPECT_THROW(augw(G, weight_gain(1.0), std::nullopt, std::nullopt, {.disturbance_inputs = {2}}),
               InvalidArgument);
  EXPECT_THROW(diagonal_weight({G}), InvalidArgument);
  EXPECT_THROW(augw(G, makeweight(10.0, 1.0, 0.1, 1, 0.01), std::nullopt, std::nullopt),
               InvalidArgument);  // sample time
}

}  // namespace
}  // namespace quell
