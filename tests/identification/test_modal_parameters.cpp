// Modal parameters of a discrete model. Oracle: three modes with known ω, ζ and shapes
// (three_modes.hpp), sampled by zero-order hold, z = e^{s Ts}: modal_parameters of the sampled
// model and of the model n4sid identifies from its noise-free record give them back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "quell/base/error.hpp"
#include "quell/identification/modal_parameters.hpp"
#include "quell/identification/n4sid.hpp"
#include "three_modes.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void expect_modes(const std::vector<IdentifiedMode>& modes, const testing::ThreeModes& three,
                  double tol) {
  ASSERT_EQ(modes.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    const IdentifiedMode& mode = modes[std::size_t(i)];
    const double f = three.frequency_hz[std::size_t(i)];
    EXPECT_NEAR(mode.frequency_hz, f, tol * f);
    EXPECT_NEAR(mode.frequency, 2 * std::numbers::pi * mode.frequency_hz, 1e-12 * mode.frequency);
    EXPECT_NEAR(mode.damping, three.damping[std::size_t(i)], tol * three.damping[std::size_t(i)]);
    EXPECT_LT((mode.shape - three.normalized_shape(i).cast<Complex>()).norm(), tol);
    EXPECT_LT(std::abs(std::exp(mode.s * three.Ts) - mode.z), 1e-14);
  }
}

TEST(ModalParameters, OfTheSampledModelAreTheContinuousModes) {
  const testing::ThreeModes three;
  // Exact map s = ln(z)/Ts of z = e^{s Ts}: rounding of expm and the eigen-decomposition.
  constexpr double kSampledTol = 1e-10;
  expect_modes(modal_parameters(three.model), three, kSampledTol);
}

TEST(ModalParameters, OfTheNoiseFreeIdentifiedModelAreTheContinuousModes) {
  const testing::ThreeModes three;
  Matrix u;
  const Matrix y = three.record(4000, u).y;
  // Issue 22: noise-free records give the modes to 1e-6.
  constexpr double kNoiseFreeTol = 1e-6;
  expect_modes(modal_parameters(n4sid(u, y, three.Ts, {.order = 6}).model), three, kNoiseFreeTol);
}

TEST(ModalParameters, RefusesAContinuousModel) {
  const StateSpace continuous(Matrix::Identity(2, 2), Matrix::Ones(2, 1), Matrix::Ones(1, 2),
                              Matrix::Zero(1, 1));
  EXPECT_THAT([&] { modal_parameters(continuous); },
              ThrowsMessage<InvalidArgument>(HasSubstr("expected a discrete model")));
}

}  // namespace
}  // namespace quell
