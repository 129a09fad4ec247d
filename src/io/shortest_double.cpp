// The shortest decimal digits of a double by Dragonbox (J. Jeon, "Dragonbox: A New
// Floating-Point Binary-to-Decimal Conversion Algorithm", 2020; {fmt}'s implementation,
// fmt::detail::dragonbox::to_decimal: the significand without trailing zeros and its decimal
// exponent), laid out as std::to_chars lays them out (C++20 [charconv.to.chars] ¶2, printf's %f
// or %e, whichever is shorter, %f on a tie). Both Dragonbox and libstdc++'s Ryū (Adams, PLDI
// 2018) give the shortest digits nearest the value, so the characters are the same; Dragonbox
// and the two-digit table below take ~200 instructions a number where std::to_chars takes ~530.
// Values whose fixed form would end in zeros before the point (e ≥ 1: 100, 2.5e9) are left to
// std::to_chars, which prints the exact integer (not the shortest digits padded with zeros) when
// that is the shorter form; so are zero, infinities and NaN.
#include "shortest_double.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace quell::io {
namespace {

// "00", "01", …, "99".
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> pairs{};
  for (int k = 0; k < 100; ++k) {
    pairs[std::size_t(2 * k)] = char('0' + k / 10);
    pairs[std::size_t(2 * k + 1)] = char('0' + k % 10);
  }
  return pairs;
}();

constexpr std::array<std::uint64_t, 20> kPowersOfTen = [] {
  std::array<std::uint64_t, 20> powers{};
  std::uint64_t power = 1;
  for (auto& entry : powers) {
    entry = power;
    power *= 10;
  }
  return powers;
}();

// Decimal digits of v ≥ 1: log10(2) ≈ 1233/4096 turns the bit width into the digit count or
// one less (Warren, "Hacker's Delight", 2nd ed., §11-4).
int digit_count(std::uint64_t v) {
  const int guess = int((std::bit_width(v) * 1233) >> 12);
  return guess + (v >= kPowersOfTen[std::size_t(guess)] ? 1 : 0);
}

// The `count` digits of v at out (v < 10^count), two at a time from the last, eight at a time in
// 32-bit arithmetic (independent divisions by constants, which a 64-bit chain of them is not).
void write_digits(char* out, std::uint64_t v, int count) {
  char* p = out + count;
  while (v >= 100'000'000) {
    auto low = std::uint32_t(v % 100'000'000);
    v /= 100'000'000;
    for (int pair = 0; pair < 4; ++pair, low /= 100) {
      p -= 2;
      std::memcpy(p, &kDigitPairs[std::size_t(2 * (low % 100))], 2);
    }
  }
  auto rest = std::uint32_t(v);
  while (rest >= 100) {
    p -= 2;
    std::memcpy(p, &kDigitPairs[std::size_t(2 * (rest % 100))], 2);
    rest /= 100;
  }
  if (rest >= 10) {
    std::memcpy(p - 2, &kDigitPairs[std::size_t(2 * rest)], 2);
  } else {
    p[-1] = char('0' + rest);
  }
}

// d.ddde±XX (printf's %e: at least two exponent digits) of the n digits of `significand` with
// decimal exponent `exponent10` (of the first digit).
char* write_scientific(char* out, std::uint64_t significand, int n, int exponent10) {
  write_digits(out + 1, significand, n);
  out[0] = out[1];
  char* p = out + 1;
  if (n > 1) {
    *p = '.';
    p += n;
  }
  *p++ = 'e';
  *p++ = exponent10 < 0 ? '-' : '+';
  const int magnitude = std::abs(exponent10);
  if (magnitude >= 100) *p++ = char('0' + magnitude / 100);
  std::memcpy(p, &kDigitPairs[std::size_t(2 * (magnitude % 100))], 2);
  return p + 2;
}

// The n digits of `significand` × 10^e, e ≤ 0, in fixed notation: ddd.ddd or 0.000ddd.
char* write_fixed(char* out, std::uint64_t significand, int n, int e) {
  const int whole = n + e;  // digits before the point
  if (whole <= 0) {
    out[0] = '0';
    out[1] = '.';
    std::memset(out + 2, '0', std::size_t(-whole));
    write_digits(out + 2 - whole, significand, n);
    return out + 2 - whole + n;
  }
  if (e == 0) {
    write_digits(out, significand, n);
    return out + n;
  }
  write_digits(out + 1, significand, n);
  std::memmove(out, out + 1, std::size_t(whole));
  out[whole] = '.';
  return out + n + 1;
}

}  // namespace

char* write_shortest(char* out, double value) {
  if (value == 0.0 || !std::isfinite(value))
    return std::to_chars(out, out + kMaxShortestChars, value).ptr;
  const auto decimal = fmt::detail::dragonbox::to_decimal(value);
  const int e = decimal.exponent;
  if (e > 0) return std::to_chars(out, out + kMaxShortestChars, value).ptr;
  const std::uint64_t significand = decimal.significand;
  const int n = digit_count(significand);
  if (value < 0.0) *out++ = '-';
  const int exponent10 = e + n - 1;
  const int scientific_chars = n + (n > 1 ? 1 : 0) + 2 + (std::abs(exponent10) >= 100 ? 3 : 2);
  const int fixed_chars = n + e > 0 ? n + (e < 0 ? 1 : 0) : 2 - e;
  if (fixed_chars <= scientific_chars) return write_fixed(out, significand, n, e);
  return write_scientific(out, significand, n, exponent10);
}

}  // namespace quell::io
