// Eigensystem realization. Oracles: systems whose Markov parameters are known exactly (h_k =
// C A^{k−1} B of a sampled modal model), so that the realization must reproduce their poles and
// frequency response to rounding; the modal parameters in closed form (z = e^{λ Ts}).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/identification/era.hpp"
#include "quell/lti/c2d.hpp"
#include "sorted_complex.hpp"
#include "three_modes.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A continuous modal model: modes at w[k] rad/s with damping zeta[k], m inputs, p outputs.
StateSpace modal(const std::vector<double>& w, const std::vector<double>& zeta, Eigen::Index m,
                 Eigen::Index p, unsigned seed) {
  const auto n = Eigen::Index(2 * w.size());
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Matrix A = Matrix::Zero(n, n), B(n, m), C(p, n);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const auto i = Eigen::Index(2 * k);
    A.block<2, 2>(i, i) << 0, 1, -w[k] * w[k], -2 * zeta[k] * w[k];
  }
  B = Matrix::NullaryExpr(n, m, [&] { return normal(rng); });
  C = Matrix::NullaryExpr(p, n, [&] { return normal(rng); });
  return StateSpace(A, B, C, Matrix::NullaryExpr(p, m, [&] { return normal(rng); }));
}

// Oracle: the sampled system itself. Three modes, 2 inputs, 3 outputs: the automatic order is
// 6 and the realization has the same poles and the same frequency response (to rounding: the
// SVD of a 150×100 Hankel matrix of a lightly damped response).
TEST(Era, RealizesASampledMimoModalModelExactly) {
  const double Ts = 0.01;
  const StateSpace sys = c2d(modal({6.0, 25.0, 70.0}, {0.02, 0.01, 0.05}, 2, 3, 5), Ts);
  const EraResult r = era(testing::markov_parameters_of(sys, 101), Ts);
  EXPECT_EQ(r.order, 6);
  EXPECT_EQ(r.model.Ts(), Ts);
  constexpr double kRealizationTol = 1e-9;
  const std::vector<Complex> identified_poles = testing::sorted_complex(poles(r.model));
  const std::vector<Complex> exact_poles = testing::sorted_complex(poles(sys));
  for (std::size_t k = 0; k < exact_poles.size(); ++k)
    EXPECT_LT(std::abs(identified_poles[k] - exact_poles[k]), kRealizationTol) << "pole " << k;
  Vector w(4);
  w << 1.0, 6.0, 25.0, 150.0;
  const FrequencyResponse identified = freqresp(r.model, w), exact = freqresp(sys, w);
  for (Eigen::Index k = 0; k < w.size(); ++k)
    EXPECT_LT((identified.response[std::size_t(k)] - exact.response[std::size_t(k)]).norm(),
              kRealizationTol * exact.response[std::size_t(k)].norm())
        << "at " << w(k) << " rad/s";
  EXPECT_LT(r.singular_values(6), 1e-10 * r.singular_values(0));  // the gap that sets the order
}

// Oracle: z = e^{λ Ts}, λ = −ζω ± iω√(1 − ζ²): the modal parameters of a SISO hammer-test-like
// response (one mode at 8.312 Hz, the 5-DOF arm's first, ζ = 0.005) from 40 samples at 200 Hz.
TEST(Era, RecoversTheFrequencyAndDampingOfAMode) {
  const double Ts = 1.0 / 200.0, w = 2 * std::numbers::pi * 8.312, zeta = 0.005;
  const StateSpace sys = c2d(modal({w}, {zeta}, 1, 1, 9), Ts);
  const EraResult r = era(testing::markov_parameters_of(sys, 40), Ts, {.order = 2});
  const ComplexVector z = poles(r.model);
  const Complex lambda = std::log(z(0)) / Ts;
  EXPECT_NEAR(std::abs(lambda), w, 1e-9 * w);
  EXPECT_NEAR(-lambda.real() / std::abs(lambda), zeta, 1e-9);
}

// Oracle, a second path: era_orders at each order is era at that order (the same SVD, the same
// rows), to the last bit.
TEST(Era, OrdersFromOneSvdAreEraAtEachOrder) {
  const double Ts = 0.01;
  const StateSpace sys = c2d(modal({6.0, 25.0, 70.0}, {0.02, 0.01, 0.05}, 2, 3, 5), Ts);
  const std::vector<Matrix> markov = testing::markov_parameters_of(sys, 61);
  const std::vector<EraResult> orders = era_orders(markov, Ts, 2, 8, 20);
  ASSERT_EQ(orders.size(), 7u);
  for (const EraResult& r : orders) {
    const EraResult one = era(markov, Ts, {.order = r.order, .rows = 20});
    EXPECT_EQ(r.rows, 20);
    EXPECT_EQ(r.model.A(), one.model.A()) << r.order;
    EXPECT_EQ(r.model.B(), one.model.B()) << r.order;
    EXPECT_EQ(r.model.C(), one.model.C()) << r.order;
  }
  EXPECT_EQ(orders.front().order, 2);
  EXPECT_THAT(
      [&] { era_orders(markov, Ts, 3, 2); },
      ThrowsMessage<InvalidArgument>(HasSubstr("expected orders 1 <= min <= max, got 3..2")));
}

// Oracle: the contract in era.hpp.
TEST(Era, BadInputNamesWhatIsWrong) {
  const std::vector<Matrix> two{Matrix::Ones(1, 1), Matrix::Ones(1, 1)};
  EXPECT_THAT([&] { era(two, 0.1); },
              ThrowsMessage<InvalidArgument>(HasSubstr("at least 3 Markov parameters")));
  std::vector<Matrix> ragged(5, Matrix::Ones(1, 1));
  ragged[3] = Matrix::Ones(2, 1);
  EXPECT_THAT([&] { era(ragged, 0.1); },
              ThrowsMessage<InvalidArgument>(HasSubstr("h3 is 2x1, expected 1x1")));
  const std::vector<Matrix> ok(5, Matrix::Ones(1, 1));
  EXPECT_THAT([&] { era(ok, 0.0); }, ThrowsMessage<InvalidArgument>(HasSubstr("Ts")));
  EXPECT_THAT([&] { era(ok, 0.1, {.rows = 4}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("rows must be in 1..3")));
  EXPECT_THAT([&] { era(ok, 0.1, {.order = 3}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("order 3 requested")));
  std::vector<Matrix> zero(5, Matrix::Zero(1, 1));
  EXPECT_THAT([&] { era(zero, 0.1); },
              ThrowsMessage<InvalidArgument>(HasSubstr("no singular value above")));
}

}  // namespace
}  // namespace quell
