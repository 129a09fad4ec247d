// Nearest-name suggestions by Levenshtein distance (Wagner and Fischer 1974, dynamic programming
// over one row).
#include "quell/yaml/nearest_name.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <numeric>

namespace quell {

int edit_distance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = int(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

std::string suggestion(std::string_view name, const std::vector<std::string>& valid) {
  if (valid.empty()) return "";
  const auto nearest = std::min_element(valid.begin(), valid.end(), [&](auto& x, auto& y) {
    return edit_distance(name, x) < edit_distance(name, y);
  });
  const int distance = edit_distance(name, *nearest);
  if (distance <= std::max<int>(2, int(nearest->size()) / 3))
    return fmt::format(" (did you mean '{}'?)", *nearest);
  return fmt::format(" (valid: {})", fmt::join(valid, ", "));
}

}  // namespace quell
