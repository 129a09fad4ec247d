// The partial stores of a sharded sweep (`--shard i/N`, docs/sweep.md) joined into one store of
// the whole grid, as if it had run in one piece.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace quell::sweep {

struct MergeSummary {
  std::int64_t points = 0;            // of the grid
  std::int64_t merged = 0;            // points in the merged store
  std::vector<std::int64_t> missing;  // points none of the parts holds, ascending
};

// Creates `out` (a new file, written beside it and renamed when complete: an interrupted merge
// leaves no partial store) holding every point of `parts`. Throws InvalidArgument for no parts,
// parts of different sweeps (another case, grid or shard count: check_same_sweep's messages),
// one shard given twice or a point held by two parts; FileError when `out` exists or as
// ResultStore::open and write.
MergeSummary merge_stores(const std::vector<std::filesystem::path>& parts,
                          const std::filesystem::path& out);

}  // namespace quell::sweep
