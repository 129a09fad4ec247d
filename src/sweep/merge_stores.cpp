// Joining the partial stores of a sharded sweep: each part checked to be of the same sweep
// (check_same_sweep, its shard aside), every record copied in one transaction into a store
// written beside `out` and renamed onto it (quell/io/atomic_file.hpp).
#include "quell/sweep/merge_stores.hpp"

#include <map>

#include "quell/base/error.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/sweep/result_store.hpp"

namespace quell::sweep {

namespace fs = std::filesystem;

MergeSummary merge_stores(const std::vector<fs::path>& parts, const fs::path& out) {
  require(!parts.empty(), "sweep merge: no stores to merge");
  std::error_code ec;
  require<FileError>(!fs::exists(out, ec), "{}: exists already (the merged store)", out.string());
  std::vector<PointRecord> records;
  std::map<std::int64_t, std::size_t> owner;  // point → the part that holds it
  StoreIdentity identity;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const ResultStore part = ResultStore::open(parts[p]);
    if (p == 0) {
      identity = part.identity();
      identity.shard.clear();
    }
    StoreIdentity wanted = identity;
    wanted.shard = part.identity().shard;
    check_same_sweep(parts[p], part.identity(), wanted);
    for (PointRecord& r : part.records()) {
      const auto [where, added] = owner.emplace(r.point, p);
      require(added, "sweep merge: point {} is in both {} and {}", r.point,
              parts[where->second].string(), parts[p].string());
      records.push_back(std::move(r));
    }
  }
  write_atomically(out, [&](const fs::path& temporary) {
    ResultStore::create(temporary, identity).write(records);
  });
  MergeSummary summary{.points = identity.points, .merged = std::int64_t(records.size())};
  for (std::int64_t k = 0; k < identity.points; ++k)
    if (!owner.contains(k)) summary.missing.push_back(k);
  return summary;
}

}  // namespace quell::sweep
