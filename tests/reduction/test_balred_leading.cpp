// The leading-HSV path of balred (a Krylov method on Wc·Wo, O(n²) for a modal A) against the
// dense square-root path on the same model (a second method), and the balanced truncation's own
// Gramians, which must be diag(σ₁..σᵣ) (a property of balanced truncation, computed anew).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/gram.hpp"
#include "quell/base/error.hpp"
#include "quell/reduction/balreal.hpp"
#include "quell/reduction/balred.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace balred_leading_test {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Both paths solve the same eigenproblem to rounding; the leading σ of these models are
// conditioned by their separation (pairs of one mode differ by O(ζ) relative).
constexpr double kSameHsv = 1e-9;
// The reduced models of both paths agree to the accuracy of the balanced states.
constexpr double kSameResponse = 1e-7;

// 150 lightly damped modes (300 states) as the thesis's models, 2 inputs, 2 outputs.
StateSpace large_modal_model() {
  return testing::random_modal_model(150, 5e-5, 50.0, 5e4, 2, 2, 11);
}

BalancedReduction reduce(const StateSpace& sys, ModredMethod method, HsvScope hsv) {
  return balred(sys, {.method = method, .order = 10, .hsv = hsv});
}

TEST(BalredLeading, AgreesWithTheDensePath) {
  const StateSpace sys = large_modal_model();
  const Vector w = Vector::LinSpaced(7, 40.0, 400.0);
  for (const ModredMethod method : {ModredMethod::truncate, ModredMethod::match_dc}) {
    const BalancedReduction leading = reduce(sys, method, HsvScope::automatic);
    const BalancedReduction dense = reduce(sys, method, HsvScope::all);
    ASSERT_FALSE(leading.all_hsv);  // 300 states ≥ kLeadingHsvMinStates: the Krylov path
    ASSERT_TRUE(dense.all_hsv);
    ASSERT_EQ(leading.hsv.size(), 12);
    ASSERT_EQ(dense.hsv.size(), 300);
    for (Eigen::Index i = 0; i < 12; ++i)
      EXPECT_NEAR(leading.hsv(i) / dense.hsv(i), 1.0, kSameHsv) << "sigma " << i + 1;
    EXPECT_EQ(leading.order.order, dense.order.order);
    // The bound of the leading path bounds the exact 2·Σ discarded σ.
    EXPECT_GE(leading.error_bound, dense.error_bound);
    const FrequencyResponse a = freqresp(leading.sys, w), b = freqresp(dense.sys, w);
    for (std::size_t k = 0; k < a.response.size(); ++k)
      EXPECT_LE((a.response[k] - b.response[k]).norm(), kSameResponse * b.response[k].norm())
          << "at " << w(Eigen::Index(k)) << " rad/s";
  }
}

// Oracle: a balanced truncation of a balanced model is balanced with the leading σ.
TEST(BalredLeading, TruncationIsBalanced) {
  const BalancedReduction r =
      reduce(large_modal_model(), ModredMethod::truncate, HsvScope::leading);
  const Matrix S = r.hsv.head(r.order.order).asDiagonal();
  const Matrix Wc = gram(r.sys, GramianType::controllability, GramMethod::dense);
  const Matrix Wo = gram(r.sys, GramianType::observability, GramMethod::dense);
  EXPECT_LE((Wc - S).norm(), kSameHsv * S.norm());
  EXPECT_LE((Wo - S).norm(), kSameHsv * S.norm());
}

// hsvd with a count: the Krylov path's leading σ against the dense path's (a second method).
TEST(BalredLeading, LeadingHsvdAgreesWithAllOfThem) {
  const StateSpace sys = large_modal_model();
  const Vector all = hsvd(sys);
  const Vector leading = hsvd(sys, 8);
  ASSERT_EQ(leading.size(), 8);
  for (Eigen::Index i = 0; i < 8; ++i)
    EXPECT_NEAR(leading(i) / all(i), 1.0, kSameHsv) << "sigma " << i + 1;
  EXPECT_EQ(hsvd(sys, 300), all);  // all of them: the dense path itself
  EXPECT_EQ(hsvd(sys, 0).size(), 0);
  EXPECT_THAT([&] { hsvd(sys, 301); },
              ThrowsMessage<InvalidArgument>(HasSubstr("count 301 is outside 0..300")));
}

TEST(BalredLeading, NeedsAnOrderAndAModalA) {
  const StateSpace sys = large_modal_model();
  EXPECT_THAT([&] { balred(sys, {.tol = 1e-3, .hsv = HsvScope::leading}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("needs an order")));
  Matrix A = sys.A();
  A(0, 5) = 1e-9;  // no longer block diagonal
  const StateSpace dense(A, sys.B(), sys.C());
  EXPECT_THAT([&] { balred(dense, {.order = 10, .hsv = HsvScope::leading}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("needs a modal")));
}

}  // namespace
}  // namespace balred_leading_test
}  // namespace quell
