// A shard of a sweep (docs/sweep.md): `--shard i/N` runs the points k with k mod N = i, so that
// N independent jobs (a Slurm job array, HTCondor, GNU parallel) share a grid without talking to
// each other, each writing its own partial store (quell/sweep/merge_stores.hpp joins them).
// Round robin rather than blocks: neighbouring points cost about the same, so every shard gets
// a like share of the slow regions of the grid.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace quell::sweep {

struct Shard {
  std::int64_t index = 0;  // i, 0 ≤ i < count
  std::int64_t count = 1;  // N ≥ 1
};

// Parses "i/N". Throws InvalidArgument "--shard TEXT: expected i/N with 0 ≤ i < N" otherwise.
Shard parse_shard(std::string_view text);

// "i/N".
std::string shard_text(const Shard& shard);

// The points of the shard among 0 … points − 1, ascending.
std::vector<std::int64_t> shard_points(const Shard& shard, std::int64_t points);

}  // namespace quell::sweep
