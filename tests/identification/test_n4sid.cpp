// Subspace identification. Oracle: the system that made the records (noise-free samples of a
// known discrete model driven by a seeded white input): the identified model has its poles and
// its frequency response, by both N4SID and MOESP.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/simulation/time_response.hpp"
#include "sorted_complex.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Two lightly damped discrete modes (z = r e^{±iφ}) and a real pole, 2 inputs, 2 outputs.
StateSpace known_system() {
  Matrix A = Matrix::Zero(5, 5);
  const auto rotation = [](double r, double phi) {
    Eigen::Matrix2d R;
    R << r * std::cos(phi), r * std::sin(phi), -r * std::sin(phi), r * std::cos(phi);
    return R;
  };
  A.block<2, 2>(0, 0) = rotation(0.98, 0.3);
  A.block<2, 2>(2, 2) = rotation(0.9, 1.1);
  A(4, 4) = 0.5;
  Matrix B(5, 2), C(2, 5), D(2, 2);
  B << 1, 0, 0, 1, 1, 1, 0.5, -1, 1, 0.3;
  C << 1, 0.2, 0.5, 0, 1, 0, 1, 0.3, 1, -0.5;
  D << 0.1, 0, 0, 0.2;
  return StateSpace(A, B, C, D, 0.01);
}

TEST(N4sid, IdentifiesTheSystemOfNoiseFreeRecordsByBothMethods) {
  const StateSpace sys = known_system();
  const Eigen::Index samples = 2000;
  std::mt19937 rng(17);
  std::normal_distribution<double> normal;
  const Matrix u = Matrix::NullaryExpr(samples, 2, [&] { return normal(rng); });
  const Vector t = Vector::LinSpaced(samples, 0.0, 0.01 * double(samples - 1));
  const Matrix y = lsim(sys, u, t).y;
  Vector w(3);
  w << 1.0, 30.0, 110.0;
  const FrequencyResponse exact = freqresp(sys, w);
  const std::vector<Complex> exact_poles = testing::sorted_complex(poles(sys));
  // Exact data: measured 1e-14 (poles) and 1.4e-14 (response), rounding in the factorizations of
  // 2000 samples; the margin is for other BLAS.
  constexpr double kNoiseFreeTol = 1e-10;
  for (const SubspaceMethod method : {SubspaceMethod::n4sid, SubspaceMethod::moesp}) {
    SCOPED_TRACE(method == SubspaceMethod::n4sid ? "n4sid" : "moesp");
    const IdentifiedModel id = n4sid(u, y, 0.01, {.method = method});
    EXPECT_EQ(id.order, 5);  // the largest gap of the singular values
    const std::vector<Complex> found = testing::sorted_complex(poles(id.model));
    ASSERT_EQ(found.size(), exact_poles.size());
    for (std::size_t k = 0; k < found.size(); ++k)
      EXPECT_LT(std::abs(found[k] - exact_poles[k]), kNoiseFreeTol) << "pole " << k;
    const FrequencyResponse g = freqresp(id.model, w);
    for (Eigen::Index k = 0; k < w.size(); ++k)
      EXPECT_LT((g.response[std::size_t(k)] - exact.response[std::size_t(k)]).norm(),
                kNoiseFreeTol * exact.response[std::size_t(k)].norm());
  }
}

// Oracle: the contract in n4sid.hpp and subspace_identification.hpp.
TEST(N4sid, BadInputNamesWhatIsWrong) {
  const Matrix u = Vector::LinSpaced(30, 0.0, 1.0), y = Matrix::Ones(30, 1);
  EXPECT_THAT([&] { n4sid(u, y, 0.0); }, ThrowsMessage<InvalidArgument>(HasSubstr("Ts")));
  EXPECT_THAT(
      [&] { n4sid(u, y, 0.1, {.block_rows = 10}); },
      ThrowsMessage<InvalidArgument>(HasSubstr("expected at least 2(m + l + 1)s - 1 = 59")));
  EXPECT_THAT([&] { n4sid(u, Matrix(Matrix::Ones(29, 1)), 0.1); },
              ThrowsMessage<InvalidArgument>(HasSubstr("u has 30 samples and y 29")));
  EXPECT_THAT([&] { n4sid(u, y, 0.1, {.order = 3, .block_rows = 3}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("order must be in 0..2")));
  // 30 samples of 1 input and 1 output: (30 + 1)/(2·3) = 5 block rows, 4 states; order 5 needs
  // 2·3·6 − 1 = 35 samples.
  EXPECT_THAT([&] { n4sid(u, y, 0.1, {.order = 5}); },
              ThrowsMessage<InvalidArgument>(
                  HasSubstr("order 5 is larger than the data allow: 30 samples of 1 inputs and 1 "
                            "outputs give at most 5 block rows, so at most 4 states (an order n "
                            "needs 35 samples)")));
  Matrix dc(30, 2);
  dc << u, Matrix::Constant(30, 1, 0.5);
  EXPECT_THAT([&] { n4sid(dc, y, 0.1); },
              ThrowsMessage<InvalidArgument>(
                  HasSubstr("input 2 is constant (0.5) over the 30 samples: it is not "
                            "persistently exciting")));
}

// Several experiments (IB01AD's sequential batches). Oracle: the model of the whole record — the
// two halves of one noise-free record as two experiments give its poles and its frequency
// response; and a design no single experiment identifies (each input excited in one experiment
// only) gives the system.
TEST(N4sid, TwoHalvesOfARecordAsTwoExperimentsGiveTheModelOfTheWhole) {
  const StateSpace sys = known_system();
  const Eigen::Index samples = 2000;
  std::mt19937 rng(17);
  std::normal_distribution<double> normal;
  const Matrix u = Matrix::NullaryExpr(samples, 2, [&] { return normal(rng); });
  const Matrix y = lsim(sys, u, Vector::LinSpaced(samples, 0.0, 0.01 * double(samples - 1))).y;
  const std::vector<Matrix> us{u.topRows(1000), u.bottomRows(1000)};
  const std::vector<Matrix> ys{y.topRows(1000), y.bottomRows(1000)};
  Vector w(3);
  w << 1.0, 30.0, 110.0;
  // Measured: the halves' poles within 9e-16 of the whole's; the tolerance as the test above.
  constexpr double kNoiseFreeTol = 1e-10;
  for (const SubspaceMethod method : {SubspaceMethod::n4sid, SubspaceMethod::moesp}) {
    SCOPED_TRACE(method == SubspaceMethod::n4sid ? "n4sid" : "moesp");
    const IdentifiedModel whole = n4sid(u, y, 0.01, {.method = method, .order = 5});
    const IdentifiedModel halves = n4sid(us, ys, 0.01, {.method = method, .order = 5});
    const std::vector<Complex> a = testing::sorted_complex(poles(whole.model));
    const std::vector<Complex> b = testing::sorted_complex(poles(halves.model));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      EXPECT_LT(std::abs(a[k] - b[k]), kNoiseFreeTol) << "pole " << k;
    const FrequencyResponse g = freqresp(whole.model, w), h = freqresp(halves.model, w);
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_LT((g.response[k] - h.response[k]).norm(), kNoiseFreeTol * g.response[k].norm());
  }
}

TEST(N4sid, OneInputExcitedPerExperimentIdentifiesTheSystemTogether) {
  const StateSpace sys = known_system();
  const Eigen::Index samples = 1500;
  std::mt19937 rng(23);
  std::normal_distribution<double> normal;
  const Vector t = Vector::LinSpaced(samples, 0.0, 0.01 * double(samples - 1));
  std::vector<Matrix> us, ys;
  for (Eigen::Index excited = 0; excited < 2; ++excited) {
    Matrix u = Matrix::Zero(samples, 2);
    u.col(excited) = Vector::NullaryExpr(samples, [&] { return normal(rng); });
    ys.push_back(lsim(sys, u, t).y);
    us.push_back(std::move(u));
  }
  EXPECT_THROW(n4sid(us[0], ys[0], 0.01, {.order = 5}), InvalidArgument);  // input 2 is 0
  const IdentifiedModel id = n4sid(us, ys, 0.01, {.order = 5});
  const std::vector<Complex> exact = testing::sorted_complex(poles(sys));
  const std::vector<Complex> found = testing::sorted_complex(poles(id.model));
  ASSERT_EQ(found.size(), exact.size());
  // Exact data: measured 6e-16; the tolerance is the noise-free 1e-8.
  for (std::size_t k = 0; k < found.size(); ++k)
    EXPECT_LT(std::abs(found[k] - exact[k]), 1e-8) << "pole " << k;
}

// Oracle: a second method — n4sid of each order on its own, with the same block rows, compresses
// the data again each time; one compression for all orders gives the same models.
TEST(N4sid, ModelsOfSeveralOrdersFromOneCompressionAreThoseOfEachOrder) {
  const StateSpace sys = known_system();
  std::mt19937 rng(29);
  std::normal_distribution<double> normal;
  const Matrix u = Matrix::NullaryExpr(1500, 2, [&] { return normal(rng); });
  const Matrix y = lsim(sys, u, Vector::LinSpaced(1500, 0.0, 0.01 * 1499.0)).y +
                   1e-3 * Matrix::NullaryExpr(1500, 2, [&] { return normal(rng); });
  const std::vector<Matrix> us{u}, ys{y};
  const std::vector<IdentifiedModel> models = n4sid_orders(us, ys, 0.01, 2, 7);
  ASSERT_EQ(models.size(), 6u);
  for (Eigen::Index order = 2; order <= 7; ++order) {
    const IdentifiedModel alone = n4sid(u, y, 0.01, {.order = order, .block_rows = 14});
    const IdentifiedModel& shared = models[std::size_t(order - 2)];
    EXPECT_EQ(shared.order, order);
    const std::vector<Complex> a = testing::sorted_complex(poles(alone.model));
    const std::vector<Complex> b = testing::sorted_complex(poles(shared.model));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      EXPECT_LT(std::abs(a[k] - b[k]), 1e-12) << "order " << order << " pole " << k;
  }
}

// Oracle: the contract in n4sid.hpp and subspace_identification.hpp.
TEST(N4sid, BadExperimentsNameWhatIsWrong) {
  const Matrix u = Vector::LinSpaced(40, 0.0, 1.0), y = Vector::LinSpaced(40, 1.0, 2.0);
  const std::vector<Matrix> us{u, u}, ys{y, Matrix(Matrix::Ones(40, 2))};
  EXPECT_THAT([&] { n4sid(us, ys, 0.1); },
              ThrowsMessage<InvalidArgument>(
                  HasSubstr("experiment 2 has 1 inputs and 2 outputs, expected 1 and 1")));
  const std::vector<Matrix> short_u{u, u.topRows(5)}, short_y{y, y.topRows(5)};
  EXPECT_THAT([&] { n4sid(short_u, short_y, 0.1, {.block_rows = 4}); },
              ThrowsMessage<InvalidArgument>(
                  HasSubstr("experiment 2 has 5 samples, expected at least 2s = 8")));
  const std::vector<Matrix> one{u};
  EXPECT_THAT([&] { n4sid(one, ys, 0.1); },
              ThrowsMessage<InvalidArgument>(HasSubstr("got 1 and 2")));
}

}  // namespace
}  // namespace quell
