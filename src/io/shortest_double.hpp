// Private to the io module: a double in its shortest exact decimal form, the text of
// std::to_chars(first, last, value) (C++20 [charconv.to.chars] ¶2: the fewest characters that
// read back to the same double, fixed notation where it is not longer than scientific) at about
// half its cost, for the writers of long tables of numbers (csv.cpp).
#pragma once

#include <cstddef>

namespace quell::io {

// The longest shortest-form text of a double: "-2.2250738585072014e-308".
constexpr std::size_t kMaxShortestChars = 24;

// Writes `value` at `out`, which has room for kMaxShortestChars characters, and returns the end
// of the text: the same characters as std::to_chars(out, out + kMaxShortestChars, value).
char* write_shortest(char* out, double value);

}  // namespace quell::io
