// quell::parse_pole_list, the text of `quell place --poles`. Oracle: the numbers as written (a
// decimal literal's double is the one the C++ compiler gives the same literal), and each
// documented error message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "quell/base/error.hpp"
#include "quell/control/pole_list.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using testing::thrown_message;

// The literals are read exactly as the compiler reads them (std::from_chars rounds correctly).
constexpr double kExact = 0.0;

void expect_poles(const std::string& text, const std::vector<Complex>& expected) {
  const ComplexVector poles = parse_pole_list(text);
  ASSERT_EQ(poles.size(), Eigen::Index(expected.size())) << text;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(poles[Eigen::Index(k)].real(), expected[k].real(), kExact) << text << " #" << k;
    EXPECT_NEAR(poles[Eigen::Index(k)].imag(), expected[k].imag(), kExact) << text << " #" << k;
  }
}

std::string message_of(const std::string& text) {
  return thrown_message<InvalidArgument>([&] { parse_pole_list(text); });
}

TEST(PoleList, ReadsRealAndComplexPolesInOrder) {
  expect_poles("-1,-2,-0.5+3i,-0.5-3i", {{-1, 0}, {-2, 0}, {-0.5, 3}, {-0.5, -3}});
  expect_poles("-4", {{-4, 0}});
}

TEST(PoleList, ImaginaryForms) {
  expect_poles("2i,-2i,i,-i,+i", {{0, 2}, {0, -2}, {0, 1}, {0, -1}, {0, 1}});
  expect_poles("-1+i,-1-i,-1+j,3j", {{-1, 1}, {-1, -1}, {-1, 1}, {0, 3}});
}

TEST(PoleList, ExponentSignsAreNotTheImaginarySign) {
  expect_poles("-1e-3+2e+1i,1e5i,-2.5E-1-1e-2i,1e-3",
               {{-1e-3, 20}, {0, 1e5}, {-0.25, -0.01}, {1e-3, 0}});
}

TEST(PoleList, SpacesAroundEntriesAndLeadingPlus) {
  expect_poles(" -1 , +2,\t-3+4i ", {{-1, 0}, {2, 0}, {-3, 4}});
}

TEST(PoleList, RefusesWhatIsNotAComplexNumber) {
  const std::string expected =
      " is not a number or a complex number (expected a, a+bi, a-bi or bi, e.g. -0.5+3i)";
  EXPECT_EQ(message_of("-1,-2x"), "--poles: '-2x'" + expected);
  EXPECT_EQ(message_of("-1,,-2"), "--poles: ''" + expected);
  EXPECT_EQ(message_of(""), "--poles: ''" + expected);
  EXPECT_EQ(message_of("+-1"), "--poles: '+-1'" + expected);
  EXPECT_EQ(message_of("1+-2i"), "--poles: '1+-2i'" + expected);
  EXPECT_EQ(message_of("1+2"), "--poles: '1+2'" + expected);
  EXPECT_EQ(message_of("1 + 2i"), "--poles: '1 + 2i'" + expected);
  EXPECT_EQ(message_of("ei"), "--poles: 'ei'" + expected);
  EXPECT_EQ(message_of("1e400"), "--poles: '1e400'" + expected);  // beyond a double
}

TEST(PoleList, RefusesNonFinitePoles) {
  EXPECT_EQ(message_of("-1,inf"), "--poles: 'inf' is not finite");
  EXPECT_EQ(message_of("nan+1i"), "--poles: 'nan+1i' is not finite");
  EXPECT_EQ(message_of("-1-infi"), "--poles: '-1-infi' is not finite");
}

TEST(PoleList, RefusesTextThatIsNotUtf8) {
  EXPECT_EQ(message_of("-1,\xC0-2"), "--poles: not UTF-8 text");
}

}  // namespace
}  // namespace quell
