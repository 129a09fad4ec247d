// The result store of a sweep (docs/sweep-store.md): one SQLite database file, a table `sweep` of
// what was swept (the case's hash, the grid, the shard), a table `variables` of the swept paths,
// and a table `points` with one row per finished point: the swept values and the scalars of
// kScalarColumns as REAL columns, the arrays of kArrayColumns as BLOBs of little-endian IEEE 754
// doubles, the tracked modes' kinds as TEXT (comma separated), the study's failure as TEXT. Each
// point is written in its own transaction, in SQLite's write-ahead log with synchronous NORMAL: a
// commit is complete once it is in the log (one write(2), ~0.1 ms), so a sweep killed at any
// instant leaves every point it committed and none half-written; a power loss may lose the last
// commits but not the file's consistency (https://www.sqlite.org/wal.html). The log (OUT.db-wal,
// OUT.db-shm) is folded into OUT.db when the last connection closes.
//
// One object is used by one thread at a time (the sweep's pool writes under its lock).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "quell/sweep/point_record.hpp"

struct sqlite3;  // SQLite's connection (sqlite3.h is included by the implementation only)

namespace quell::sweep {

// The format of the store, kept in sweep.format (a store of another format is refused). Format 2
// added the tracked-mode arrays, format 3 their kinds (tracked_kinds).
inline constexpr std::string_view kStoreFormat = "quell sweep store 4";

struct StoreIdentity {
  std::string case_file;               // as given to the sweep (not compared)
  std::string case_hash;               // case_hash of its text
  std::string grid;                    // SweepGrid::description
  std::vector<std::string> variables;  // SweepGrid::paths
  std::int64_t points = 0;             // of the whole grid
  std::string shard;                   // "" for the whole grid, else "i/N" (docs/sweep.md)
};

// Throws InvalidArgument "STORE: a store of another case …" / "… of another grid …" / "… of
// shard …" when `found` (a store's) is not `wanted`'s sweep, so that --resume cannot mix two.
void check_same_sweep(const std::filesystem::path& store, const StoreIdentity& found,
                      const StoreIdentity& wanted);

class ResultStore {
 public:
  // A new store at `path`; FileError when the file exists or cannot be created.
  static ResultStore create(const std::filesystem::path& path, const StoreIdentity& identity);
  // An existing store; FileError when it does not exist, is not an SQLite database or not a
  // quell sweep store of kStoreFormat.
  static ResultStore open(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  const StoreIdentity& identity() const { return identity_; }

  // The points the store holds, ascending.
  std::vector<std::int64_t> completed() const;
  // Every record, by point.
  std::vector<PointRecord> records() const;

  // Writes one point, or several, in one transaction. Throws InvalidArgument when a record's
  // swept values do not match the variables or a tracked kind is empty or holds a comma, FileError
  // when the point is already stored or SQLite fails (disk full: nothing of the transaction is
  // written).
  void write(const PointRecord& record);
  void write(const std::vector<PointRecord>& records);

 private:
  struct Close {
    void operator()(sqlite3* db) const;
  };
  ResultStore(std::filesystem::path path, std::unique_ptr<sqlite3, Close> db);

  std::filesystem::path path_;
  std::unique_ptr<sqlite3, Close> db_;
  StoreIdentity identity_;
};

}  // namespace quell::sweep
