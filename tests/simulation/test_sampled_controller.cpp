// Tests of StateSpaceController: stepping a discrete model sample by sample reproduces lsim of
// the same model (a second route through the same difference equations, computed blockwise).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "quell/base/error.hpp"
#include "quell/simulation/sampled_controller.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Both routes add the same products in a different order: rounding only.
constexpr double kRoundingTol = 1e-12;

TEST(StateSpaceController, StepsAsLsim) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  const auto random = [&](Eigen::Index r, Eigen::Index c) {
    return Matrix(Matrix::NullaryExpr(r, c, [&] { return gauss(rng); }));
  };
  // A stable discrete model: ‖A‖∞ = 0.9 bounds its spectral radius.
  Matrix A = random(4, 4);
  A *= 0.9 / A.cwiseAbs().rowwise().sum().maxCoeff();
  const StateSpace K(A, random(4, 2), random(3, 4), random(3, 2), 0.01);
  const Eigen::Index samples = 200;
  const Matrix y = random(samples, 2);
  const Vector t = Vector::LinSpaced(samples, 0.0, 0.01 * double(samples - 1));
  const SimulationResult reference = lsim(K, y, t);

  StateSpaceController k(K);
  Vector u;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < samples; ++i) {
    k.step(y.row(i).transpose(), u);
    worst = std::max(worst, (u - reference.y.row(i).transpose()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, kRoundingTol * reference.y.cwiseAbs().maxCoeff());

  // reset() starts over: the first command is D y₀ again.
  k.reset();
  k.step(y.row(0).transpose(), u);
  EXPECT_LT((u - reference.y.row(0).transpose()).cwiseAbs().maxCoeff(), kRoundingTol);
}

TEST(StateSpaceController, RejectsContinuousModelsAndWrongLengths) {
  const StateSpace continuous(Matrix::Identity(1, 1) * -1.0, Matrix::Ones(1, 1),
                              Matrix::Ones(1, 1));
  EXPECT_THAT([&] { StateSpaceController{continuous}; },
              ThrowsMessage<InvalidArgument>(HasSubstr("must be discrete")));
  StateSpaceController k(StateSpace(Matrix::Zero(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                                    Matrix::Zero(1, 1), 0.1));
  Vector u;
  EXPECT_THAT([&] { k.step(Vector::Ones(2), u); },
              ThrowsMessage<InvalidArgument>(HasSubstr("y has 2 entries, expected 1")));
}

}  // namespace
}  // namespace quell
