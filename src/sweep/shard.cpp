// Round-robin shards of a sweep's points (static cyclic distribution; Hummel, Schonberg & Flynn
// 1992, "Factoring: a method for scheduling parallel loops", CACM 35(8), §2).
#include "quell/sweep/shard.hpp"

#include <fmt/format.h>

#include <charconv>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"

namespace quell::sweep {
namespace {

bool whole_number(std::string_view text, std::int64_t& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

Shard parse_shard(std::string_view text) {
  require(is_valid_utf8(text), "--shard {}: not UTF-8 text", valid_utf8(text));
  const std::size_t slash = text.find('/');
  Shard shard;
  const bool valid = slash != std::string_view::npos &&
                     whole_number(text.substr(0, slash), shard.index) &&
                     whole_number(text.substr(slash + 1), shard.count) && shard.count >= 1 &&
                     shard.index >= 0 && shard.index < shard.count;
  require(valid, "--shard {}: expected i/N with 0 <= i < N (whole numbers)", text);
  return shard;
}

std::string shard_text(const Shard& shard) {
  return fmt::format("{}/{}", shard.index, shard.count);
}

std::vector<std::int64_t> shard_points(const Shard& shard, std::int64_t points) {
  std::vector<std::int64_t> result;
  for (std::int64_t k = shard.index; k < points; k += shard.count) result.push_back(k);
  return result;
}

}  // namespace quell::sweep
