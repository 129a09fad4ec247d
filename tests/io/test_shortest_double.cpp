// io::write_shortest against std::to_chars (libstdc++'s Ryū: a second implementation of the same
// contract, C++20 [charconv.to.chars] ¶2) on seeded random doubles of every kind, and against
// texts known by hand.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "io/shortest_double.hpp"

namespace quell::io {
namespace {

std::string shortest(double value) {
  char text[kMaxShortestChars];
  return {text, write_shortest(text, value)};
}

std::string to_chars(double value) {
  char text[kMaxShortestChars];
  return {text, std::to_chars(text, text + kMaxShortestChars, value).ptr};
}

// Oracle: hand-checked shortest texts: fixed where it is not longer than scientific (0.001 and
// 1e-03 are both 5 characters: fixed; 0.0001 is longer than 1e-04), two exponent digits at least,
// and all 17 digits of the smallest normal double.
TEST(ShortestDouble, KnownTexts) {
  EXPECT_EQ(shortest(0.1), "0.1");
  EXPECT_EQ(shortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest(0.001), "0.001");
  EXPECT_EQ(shortest(1e-4), "1e-04");
  EXPECT_EQ(shortest(1.5e-4), "0.00015");
  EXPECT_EQ(shortest(-2.5), "-2.5");
  EXPECT_EQ(shortest(12.375), "12.375");
  EXPECT_EQ(shortest(100.0), "100");
  EXPECT_EQ(shortest(1e21), "1e+21");
  EXPECT_EQ(shortest(1e-300), "1e-300");
  EXPECT_EQ(shortest(4.9e-324), "5e-324");
  EXPECT_EQ(shortest(-2.2250738585072014e-308), "-2.2250738585072014e-308");
  EXPECT_EQ(shortest(1.7976931348623157e308), "1.7976931348623157e+308");
  EXPECT_EQ(shortest(0.0), "0");
  EXPECT_EQ(shortest(-0.0), "-0");
}

// Oracle: std::to_chars, character for character, on 2·10⁶ seeded doubles of four kinds: random
// bit patterns (every exponent, subnormals), random binary fractions, short decimals k/10^e
// (the typical data: ties between the fixed and scientific layouts), and integers times powers
// of ten (trailing zeros, the cases left to std::to_chars), each with both signs.
TEST(ShortestDouble, MatchesToCharsOnSeededDoubles) {
  std::mt19937_64 random(16);
  int mismatches = 0;
  const auto check = [&](double value) {
    if (!std::isfinite(value)) return;
    for (const double signed_value : {value, -value})
      if (shortest(signed_value) != to_chars(signed_value) && ++mismatches <= 10)
        ADD_FAILURE() << to_chars(signed_value) << " printed as " << shortest(signed_value);
  };
  for (int k = 0; k < 250'000; ++k) {
    check(std::bit_cast<double>(random()));
    check(std::ldexp(double(random() >> 11), -int(random() % 1100)));
    check(double(random() % 100'000'000) / std::pow(10.0, double(random() % 30)));
    check(double(random() % 100'000) * std::pow(10.0, double(int(random() % 60) - 30)));
  }
  EXPECT_EQ(mismatches, 0);
}

// Oracle: std::to_chars at the layout's edges: every power of ten and its two neighbours, and the
// limits of the type.
TEST(ShortestDouble, MatchesToCharsAtPowersOfTenAndLimits) {
  using limits = std::numeric_limits<double>;
  for (int e = -323; e <= 308; ++e) {
    const double power = std::pow(10.0, e);
    for (const double value : {power, std::nextafter(power, 0.0), std::nextafter(power, 2 * power)})
      EXPECT_EQ(shortest(value), to_chars(value)) << value;
  }
  for (const double value : {limits::min(), limits::max(), limits::denorm_min(), limits::epsilon(),
                             9007199254740992.0, 9007199254740993.0, 123456789012345680000.0})
    EXPECT_EQ(shortest(value), to_chars(value)) << value;
}

}  // namespace
}  // namespace quell::io
