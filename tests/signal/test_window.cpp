// Tests of the data windows. Oracles: closed-form values of the cosine sums at k = 0, n/4, n/2
// (MATLAB's documented hamming(5), hann(5), blackman(5)), and the definition of the periodic
// window as the symmetric window of n + 1 points without its last.
#include <gtest/gtest.h>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/signal/window.hpp"

namespace quell {
namespace {

// The cosines at multiples of π/2 are exact up to one rounding of cos.
constexpr double kExact = 1e-15;

TEST(Window, SymmetricFivePointWindowsHaveTheirClosedFormValues) {
  Eigen::VectorXd hamming(5), hann(5), blackman(5);
  hamming << 0.08, 0.54, 1.0, 0.54, 0.08;
  hann << 0.0, 0.5, 1.0, 0.5, 0.0;
  blackman << 0.0, 0.34, 1.0, 0.34, 0.0;
  EXPECT_TRUE(testing::matrices_near(window(WindowType::hamming, 5), hamming, kExact));
  EXPECT_TRUE(testing::matrices_near(window(WindowType::hann, 5), hann, kExact));
  EXPECT_TRUE(testing::matrices_near(window(WindowType::blackman, 5), blackman, kExact));
  EXPECT_TRUE(
      testing::matrices_near(window(WindowType::rectangular, 5), Eigen::VectorXd::Ones(5), 0.0));
}

TEST(Window, SymmetricWindowsAreExactlySymmetric) {
  for (const WindowType type : {WindowType::hamming, WindowType::hann, WindowType::blackman}) {
    const Eigen::VectorXd w = window(type, 101);
    EXPECT_EQ(w, w.reverse().eval());
    EXPECT_NEAR(w(50), 1.0, kExact);
  }
}

TEST(Window, PeriodicIsTheSymmetricOfOneMorePointTruncated) {
  for (const WindowType type : {WindowType::hamming, WindowType::hann, WindowType::blackman}) {
    const Eigen::VectorXd periodic = window(type, 64, WindowSymmetry::periodic);
    EXPECT_TRUE(testing::matrices_near(periodic, window(type, 65).head(64), 0.0));
  }
  Eigen::VectorXd hamming4(4);  // periodic hamming(4): cos(0), cos(π/2), cos(π), cos(3π/2)
  hamming4 << 0.08, 0.54, 1.0, 0.54;
  EXPECT_TRUE(testing::matrices_near(window(WindowType::hamming, 4, WindowSymmetry::periodic),
                                     hamming4, kExact));
}

TEST(Window, SinglePointIsOneAndBadInputsThrow) {
  EXPECT_EQ(window(WindowType::hann, 1)(0), 1.0);
  EXPECT_THROW(window(WindowType::hann, 0), InvalidArgument);
  EXPECT_EQ(parse_window_type("rect"), WindowType::rectangular);
  EXPECT_EQ(parse_window_type("blackman"), WindowType::blackman);
  EXPECT_THROW(parse_window_type("kaiser"), InvalidArgument);
}

}  // namespace
}  // namespace quell
