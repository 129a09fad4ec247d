// Tests of quell::DescriptorSystem and its analysis. Oracle: a descriptor model built as
// (E, E·F, E·G, C, D) from an explicit model (F, G, C, D) is that model: its explicit form gives
// back F and G, its poles are eig(F) (quell::poles of the explicit model), its Gramians are the
// explicit model's (quell::gram, SB03MD), its frequency response is the explicit model's
// (quell::freqresp), the products of its Gramian factors (SG03BD) are those Gramians (SG03AD),
// its zeros (AG08BD) are the explicit model's (AB08ND); a singular E has its infinite poles
// counted and no explicit form, and its zeros are those of the hand-derived explicit model.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "matrix_compare.hpp"
#include "quell/analysis/descriptor_analysis.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/gram.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/analysis/zero.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using testing::matrices_near;

// E has condition ~10 here: the conversions lose about one digit against the explicit model.
constexpr double kEquivalenceTolerance = 1e-11;

struct Pair {
  StateSpace explicit_model;
  DescriptorSystem descriptor;
};

// A lightly damped mode, a real pole and a fast mode; E = 2I + 0.3·randn (seed 18).
Pair seeded_pair(double Ts) {
  std::mt19937 rng(18);
  std::normal_distribution<double> n(0.0, 1.0);
  const auto random = [&](Eigen::Index r, Eigen::Index c) {
    return Matrix(r, c).unaryExpr([&](double) { return n(rng); }).eval();
  };
  Matrix F = Matrix::Zero(5, 5);
  F.block(0, 0, 2, 2) << 0.0, 1.0, -4.0, -0.02;
  F(2, 2) = -0.5;
  F.block(3, 3, 2, 2) << 0.0, 1.0, -400.0, -4.0;
  if (Ts > 0.0) F = 0.5 * Matrix::Identity(5, 5) + 0.05 * random(5, 5);  // |λ| < 1
  const Matrix G = random(5, 2), C = random(2, 5), D = random(2, 2);
  const Matrix E = 2.0 * Matrix::Identity(5, 5) + 0.3 * random(5, 5);
  return {StateSpace(F, G, C, D, Ts), DescriptorSystem(E, E * F, E * G, C, D, Ts)};
}

std::vector<Complex> sorted(const ComplexVector& v) {
  std::vector<Complex> s(v.begin(), v.end());
  std::sort(s.begin(), s.end(), [](Complex a, Complex b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return s;
}

TEST(Descriptor, EqualsItsExplicitForm) {
  const Pair p = seeded_pair(0.0);
  const StateSpace converted = explicit_state_space(p.descriptor);
  EXPECT_TRUE(matrices_near(converted.A(), p.explicit_model.A(), kEquivalenceTolerance));
  EXPECT_TRUE(matrices_near(converted.B(), p.explicit_model.B(), kEquivalenceTolerance));
  const GeneralizedEigenvalues g = poles(p.descriptor);
  EXPECT_EQ(g.infinite, 0);
  const auto expected = sorted(poles(p.explicit_model)), got = sorted(g.finite);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k)
    EXPECT_LT(std::abs(got[k] - expected[k]), kEquivalenceTolerance * std::abs(expected[k])) << k;
  for (const GramianType type : {GramianType::controllability, GramianType::observability}) {
    const Matrix W = gram(p.explicit_model, type);
    EXPECT_LT((gram(p.descriptor, type) - W).norm(), kEquivalenceTolerance * W.norm());
  }
  const Vector w = (Vector(4) << 0.0, 2.0, 20.0, 1e3).finished();
  const FrequencyResponse fr = freqresp(p.explicit_model, w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const ComplexMatrix& G = fr.response[static_cast<std::size_t>(k)];
    EXPECT_LT((freqresp(p.descriptor, w(k)) - G).norm(), kEquivalenceTolerance * G.norm()) << k;
  }
}

TEST(Descriptor, DiscreteGramiansEqualTheExplicitOnes) {
  const Pair p = seeded_pair(0.01);
  for (const GramianType type : {GramianType::controllability, GramianType::observability}) {
    const Matrix W = gram(p.explicit_model, type);
    EXPECT_LT((gram(p.descriptor, type) - W).norm(), kEquivalenceTolerance * W.norm());
  }
  const FrequencyResponse fr = freqresp(p.explicit_model, Vector::Constant(1, 30.0));
  EXPECT_LT((freqresp(p.descriptor, 30.0) - fr.response[0]).norm(),
            kEquivalenceTolerance * fr.response[0].norm());
}

// Oracle: SG03AD's Gramians (gram) against the products of SG03BD's factors (gram_factor), both
// times; the factors are upper triangular.
TEST(Descriptor, GramianFactorsMultiplyToTheGramians) {
  for (const double Ts : {0.0, 0.01}) {
    const Pair p = seeded_pair(Ts);
    for (const GramianType type : {GramianType::controllability, GramianType::observability}) {
      const Matrix W = gram(p.descriptor, type), R = gram_factor(p.descriptor, type);
      EXPECT_TRUE(R.isUpperTriangular(0.0));
      EXPECT_GE(R.diagonal().minCoeff(), 0.0);
      EXPECT_LT((R.transpose() * R - W).norm(), kEquivalenceTolerance * W.norm()) << Ts;
    }
  }
}

// Oracle: the zeros of the descriptor model (AG08BD) are those of its explicit form (AB08ND on
// (F, G, C, D)); square with D invertible: no infinite zero.
TEST(Descriptor, ZerosEqualThoseOfTheExplicitForm) {
  const Pair p = seeded_pair(0.0);
  const DescriptorZeros z = zero(p.descriptor);
  const ComplexVector expected = zero(p.explicit_model);
  ASSERT_EQ(z.finite.size(), expected.size());
  ASSERT_EQ(z.finite.size(), 5);  // D invertible: n zeros, the poles of the inverse system
  // Matched by distance, not by a sort: a complex pair's real parts differ at rounding level
  // between the two computations, which can swap the pair in a sorted order.
  for (const Complex e : expected)
    EXPECT_LT((z.finite.array() - e).abs().minCoeff(), kEquivalenceTolerance * std::abs(e)) << e;
  EXPECT_EQ(z.infinite, 0);
  EXPECT_EQ(z.normal_rank, 5 + 2);
}

// Oracle (by hand): E = diag(1, 0), A = diag(−2, 1): x1' = −2 x1 + u, 0 = x2 + u; G(s) =
// 1/(s + 2) − 1 with C = [1 1]: one finite pole −2, one infinite, no explicit form.
TEST(Descriptor, SingularEHasInfinitePoles) {
  const Matrix E = Eigen::Vector2d(1.0, 0.0).asDiagonal();
  const Matrix A = Eigen::Vector2d(-2.0, 1.0).asDiagonal();
  const DescriptorSystem sys(E, A, Matrix::Ones(2, 1), Matrix::Ones(1, 2), Matrix::Zero(1, 1));
  const GeneralizedEigenvalues g = poles(sys);
  EXPECT_EQ(g.infinite, 1);
  ASSERT_EQ(g.finite.size(), 1);
  EXPECT_NEAR(g.finite(0).real(), -2.0, 1e-12);
  EXPECT_NEAR(freqresp(sys, 1.0)(0, 0).real(), (1.0 / Complex(2.0, 1.0) - 1.0).real(), 1e-12);
  EXPECT_THAT([&] { (void)explicit_state_space(sys); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("E is singular")));
  // G(s) = 1/(s + 2) − 1 = −(s + 1)/(s + 2), the explicit (−2, 1, 1, −1): one zero at −1.
  const DescriptorZeros z = zero(sys);
  ASSERT_EQ(z.finite.size(), 1);
  EXPECT_NEAR(std::abs(z.finite(0) - Complex(-1.0, 0.0)), 0.0, 1e-12);
  const ComplexVector explicit_zero =
      zero(StateSpace(Matrix::Constant(1, 1, -2.0), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                      Matrix::Constant(1, 1, -1.0)));
  EXPECT_NEAR(std::abs(z.finite(0) - explicit_zero(0)), 0.0, 1e-12);
  EXPECT_THAT([&] { (void)gram(sys, GramianType::controllability); },
              ::testing::ThrowsMessage<NumericalError>(HasSubstr("1 infinite poles")));
  EXPECT_THAT(
      [] {
        (void)DescriptorSystem(Matrix::Identity(3, 3), -Matrix::Identity(2, 2), Matrix::Ones(2, 1),
                               Matrix::Ones(1, 2), Matrix::Zero(1, 1));
      },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("E must be 2x2 (as A), got 3x3")));
}

}  // namespace
}  // namespace quell
