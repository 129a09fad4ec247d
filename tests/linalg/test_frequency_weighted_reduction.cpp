// Fault injection at the Fortran boundary (issue 24): SLICOT AB09ID given weights it cannot use
// reports INFO > 0, and quell::frequency_weighted_reduction turns that into a NumericalError with
// the routine's reason. Oracle: AB09ID's documentation (SLICOT Library, "Error Indicator"):
// INFO = 5 when DICO = 'C' and AV has an observable eigenvalue on the imaginary axis, INFO = 8
// when AW has a controllable one; an integrator 1/s is such a weight (pole 0, observable and
// controllable).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "quell/base/error.hpp"
#include "quell/linalg/frequency_weighted_reduction.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// A stable two-state model with distinct poles (−1, −2), reducible to one state.
StateMatrices two_pole_model() {
  return {Matrix{{-1.0, 0.0}, {0.0, -2.0}}, Matrix{{1.0}, {1.0}}, Matrix{{1.0, 1.0}},
          Matrix::Zero(1, 1)};
}

// The integrator 1/s: A = 0, B = C = 1, D = 0.
StateMatrices integrator() {
  return {Matrix::Zero(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1), Matrix::Zero(1, 1)};
}

TEST(FrequencyWeightedReduction, OutputWeightWithAPoleOnTheAxisIsAb09idInfo5) {
  EXPECT_THAT(
      [] {
        (void)frequency_weighted_reduction(two_pole_model(), integrator(), std::nullopt, 1, false,
                                           false);
      },
      ::testing::ThrowsMessage<NumericalError>(
          HasSubstr("the output weight V has an observable pole on the stability "
                    "boundary (AB09ID INFO = 5)")));
}

TEST(FrequencyWeightedReduction, InputWeightWithAPoleOnTheAxisIsAb09idInfo8) {
  EXPECT_THAT(
      [] {
        (void)frequency_weighted_reduction(two_pole_model(), std::nullopt, integrator(), 1, false,
                                           false);
      },
      ::testing::ThrowsMessage<NumericalError>(
          HasSubstr("the input weight W has a controllable pole on the stability "
                    "boundary (AB09ID INFO = 8)")));
}

// The same weights shifted off the axis, 1/(s + 1), are accepted (the failure is the pole's
// place, not the call): the second method is the contract's own success path.
TEST(FrequencyWeightedReduction, TheSameWeightOffTheAxisReduces) {
  StateMatrices lag = integrator();
  lag.A(0, 0) = -1.0;
  const WeightedReductionResult r =
      frequency_weighted_reduction(two_pole_model(), lag, lag, 1, false, false);
  EXPECT_EQ(r.reduced.A.rows(), 1);
}

}  // namespace
}  // namespace quell
