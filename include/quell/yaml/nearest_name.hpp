// Suggests the valid name closest to a misspelt one (Levenshtein edit distance; Wagner and
// Fischer 1974, "The string-to-string correction problem", J. ACM 21).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace quell {

// Edit distance between a and b (insertions, deletions, substitutions, each cost 1).
int edit_distance(std::string_view a, std::string_view b);

// " (did you mean 'X'?)" for the nearest of `valid`, or " (valid: a, b, c)" when nothing is
// close; "" when `valid` is empty.
std::string suggestion(std::string_view name, const std::vector<std::string>& valid);

}  // namespace quell
