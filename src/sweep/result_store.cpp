// The SQLite result store of a sweep (docs/sweep-store.md), on SQLite's C interface
// (https://www.sqlite.org/cintro.html): prepared statements, one transaction per write, a busy
// timeout so that a reader (Python, an export) does not make a write fail.
#include "quell/sweep/result_store.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sqlite3.h>

#include <bit>
#include <charconv>
#include <cstring>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"

namespace quell::sweep {
namespace {

namespace fs = std::filesystem;

// How long a write waits for a reader's lock before failing (SQLITE_BUSY).
constexpr int kBusyTimeoutMs = 10'000;

struct Finalize {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Statement = std::unique_ptr<sqlite3_stmt, Finalize>;

[[noreturn]] void fail(sqlite3* db, const fs::path& path, std::string_view what) {
  // SQLite's message may quote a name from the file: bytes that are not UTF-8 are replaced.
  throw FileError(fmt::format("{}: {}: {}", path.string(), what, valid_utf8(sqlite3_errmsg(db))));
}

void execute(sqlite3* db, const fs::path& path, const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message != nullptr ? valid_utf8(message) : "unknown error";
    sqlite3_free(message);
    throw FileError(fmt::format("{}: {}", path.string(), text));
  }
}

Statement prepare(sqlite3* db, const fs::path& path, const std::string& sql) {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK)
    fail(db, path, "cannot read the store");
  return Statement(statement);
}

// The status of sqlite3_step after the last row: SQLITE_DONE, or the read failed (a corrupted
// page, an I/O error), which must not pass for the end of the rows.
void check_done(sqlite3* db, const fs::path& path, int status) {
  if (status != SQLITE_DONE) fail(db, path, "cannot read the store");
}

// "NAME" as an SQL identifier (a swept path holds dots and brackets).
std::string sql_identifier(std::string_view name) {
  std::string result = "\"";
  for (const char c : name) result += c == '"' ? std::string("\"\"") : std::string(1, c);
  return result + "\"";
}

// The array as little-endian IEEE 754 doubles, whatever the machine's byte order.
std::string blob(const std::vector<double>& values) {
  std::string bytes(values.size() * 8, '\0');
  for (std::size_t k = 0; k < values.size(); ++k) {
    const auto bits = std::bit_cast<std::uint64_t>(values[k]);
    for (std::size_t b = 0; b < 8; ++b) bytes[8 * k + b] = char((bits >> (8 * b)) & 0xff);
  }
  return bytes;
}

std::vector<double> doubles(const void* data, int size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::vector<double> values(std::size_t(size) / 8);
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::uint64_t bits = 0;
    for (std::size_t b = 0; b < 8; ++b) bits |= std::uint64_t(bytes[8 * k + b]) << (8 * b);
    values[k] = std::bit_cast<double>(bits);
  }
  return values;
}

// The kinds "vertical,lateral,ball_screw" of the column tracked_kinds as a list ({} for "").
std::vector<std::string> kinds(const std::string& text) {
  std::vector<std::string> list;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    list.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return list;
}

std::string text_column(sqlite3_stmt* s, int column) {
  const unsigned char* text = sqlite3_column_text(s, column);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text)) : std::string();
}

std::vector<std::string> point_columns(const StoreIdentity& identity) {
  std::vector<std::string> columns{"point"};
  for (const std::string& path : identity.variables) columns.push_back(sql_identifier(path));
  for (const std::string_view name : kScalarColumns) columns.emplace_back(name);
  for (const std::string_view name : kArrayColumns) columns.emplace_back(name);
  columns.emplace_back("tracked_kinds");
  columns.emplace_back("error");
  columns.emplace_back("seconds");
  return columns;
}

std::string schema(const StoreIdentity& identity) {
  std::vector<std::string> columns{"point INTEGER PRIMARY KEY"};
  for (const std::string& path : identity.variables)
    columns.push_back(sql_identifier(path) + " REAL NOT NULL");
  for (const std::string_view name : kScalarColumns)
    columns.push_back(fmt::format("{} REAL", name));
  for (const std::string_view name : kArrayColumns) columns.push_back(fmt::format("{} BLOB", name));
  columns.emplace_back("tracked_kinds TEXT");
  columns.emplace_back("error TEXT");
  columns.emplace_back("seconds REAL");
  return fmt::format(
      "CREATE TABLE sweep (key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "CREATE TABLE variables (position INTEGER PRIMARY KEY, path TEXT NOT NULL);"
      "CREATE TABLE points ({});",
      fmt::join(columns, ", "));
}

std::vector<std::pair<std::string, std::string>> identity_rows(const StoreIdentity& identity) {
  return {{"format", std::string(kStoreFormat)},       {"case_file", identity.case_file},
          {"case_hash", identity.case_hash},           {"grid", identity.grid},
          {"points", std::to_string(identity.points)}, {"shard", identity.shard}};
}

void bind_text(sqlite3* db, const fs::path& path, sqlite3_stmt* s, int index,
               const std::string& text) {
  if (sqlite3_bind_text(s, index, text.c_str(), int(text.size()), SQLITE_TRANSIENT) != SQLITE_OK)
    fail(db, path, "cannot write");
}

void step_done(sqlite3* db, const fs::path& path, sqlite3_stmt* s, std::string_view what) {
  if (sqlite3_step(s) != SQLITE_DONE) fail(db, path, what);
  sqlite3_reset(s);
  sqlite3_clear_bindings(s);
}

// The grid's point count as the store keeps it (sweep.points, decimal text).
std::int64_t point_count(const std::string& text, const fs::path& path) {
  std::int64_t points = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), points);
  require<FileError>(error == std::errc() && end == text.data() + text.size() && points >= 0,
                     "{}: the store's point count '{}' is not a count", path.string(),
                     valid_utf8(text));
  return points;
}

StoreIdentity read_identity(sqlite3* db, const fs::path& path) {
  const Statement rows = prepare(db, path, "SELECT key, value FROM sweep");
  StoreIdentity identity;
  std::string format;
  int status = SQLITE_DONE;
  while ((status = sqlite3_step(rows.get())) == SQLITE_ROW) {
    const std::string key = text_column(rows.get(), 0);
    const std::string value = text_column(rows.get(), 1);
    if (key == "format") format = value;
    if (key == "case_file") identity.case_file = value;
    if (key == "case_hash") identity.case_hash = value;
    if (key == "grid") identity.grid = value;
    if (key == "points") identity.points = point_count(value, path);
    if (key == "shard") identity.shard = value;
  }
  check_done(db, path, status);
  require<FileError>(
      format == kStoreFormat, "{}: not a store of quell sweep ({}, expected '{}')", path.string(),
      format.empty() ? "no format" : "format '" + valid_utf8(format) + "'", kStoreFormat);
  const Statement variables = prepare(db, path, "SELECT path FROM variables ORDER BY position");
  while ((status = sqlite3_step(variables.get())) == SQLITE_ROW)
    identity.variables.push_back(text_column(variables.get(), 0));
  check_done(db, path, status);
  return identity;
}

sqlite3* connect(const fs::path& path, int flags) {
  sqlite3* db = nullptr;
  const int status = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
  if (status != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(status);
    sqlite3_close(db);
    throw FileError(fmt::format("{}: cannot open the result store ({})", path.string(), message));
  }
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  // Write-ahead log, synced at checkpoints only: a commit is one write(2) to the log, which a
  // killed process cannot undo (the kernel has it); a power loss may lose the last commits,
  // never the file's consistency (https://www.sqlite.org/wal.html, pragma synchronous).
  try {
    execute(db, path, "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL");
  } catch (...) {
    sqlite3_close(db);
    throw;
  }
  return db;
}

}  // namespace

void ResultStore::Close::operator()(sqlite3* db) const { sqlite3_close(db); }

void check_same_sweep(const fs::path& store, const StoreIdentity& found,
                      const StoreIdentity& wanted) {
  require(found.case_hash == wanted.case_hash,
          "{}: a store of another case ({}, hash {}; this case's hash is {}): not resumed",
          store.string(), found.case_file, found.case_hash, wanted.case_hash);
  require(found.grid == wanted.grid && found.variables == wanted.variables &&
              found.points == wanted.points,
          "{}: a store of another grid ({}; this sweep's is {}): not resumed", store.string(),
          found.grid, wanted.grid);
  require(found.shard == wanted.shard, "{}: a store of {}, not of {}: not resumed", store.string(),
          found.shard.empty() ? "the whole grid" : "shard " + found.shard,
          wanted.shard.empty() ? "the whole grid" : "shard " + wanted.shard);
}

ResultStore::ResultStore(fs::path path, std::unique_ptr<sqlite3, Close> db)
    : path_(std::move(path)), db_(std::move(db)) {}

ResultStore ResultStore::create(const fs::path& path, const StoreIdentity& identity) {
  std::error_code ec;
  require<FileError>(!fs::exists(path, ec), "{}: exists already (the result store)", path.string());
  ResultStore store(path, std::unique_ptr<sqlite3, Close>(
                              connect(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE)));
  sqlite3* db = store.db_.get();
  execute(db, path, "BEGIN");
  execute(db, path, schema(identity));
  const Statement key = prepare(db, path, "INSERT INTO sweep (key, value) VALUES (?, ?)");
  for (const auto& [name, value] : identity_rows(identity)) {
    bind_text(db, path, key.get(), 1, name);
    bind_text(db, path, key.get(), 2, value);
    step_done(db, path, key.get(), "cannot write");
  }
  const Statement variable =
      prepare(db, path, "INSERT INTO variables (position, path) VALUES (?, ?)");
  for (std::size_t k = 0; k < identity.variables.size(); ++k) {
    sqlite3_bind_int64(variable.get(), 1, std::int64_t(k));
    bind_text(db, path, variable.get(), 2, identity.variables[k]);
    step_done(db, path, variable.get(), "cannot write");
  }
  execute(db, path, "COMMIT");
  store.identity_ = identity;
  return store;
}

ResultStore ResultStore::open(const fs::path& path) {
  std::error_code ec;
  require<FileError>(fs::is_regular_file(path, ec), "{}: no such result store", path.string());
  ResultStore store(path, std::unique_ptr<sqlite3, Close>(connect(path, SQLITE_OPEN_READWRITE)));
  store.identity_ = read_identity(store.db_.get(), path);
  return store;
}

std::vector<std::int64_t> ResultStore::completed() const {
  const Statement s = prepare(db_.get(), path_, "SELECT point FROM points ORDER BY point");
  std::vector<std::int64_t> points;
  int status = SQLITE_DONE;
  while ((status = sqlite3_step(s.get())) == SQLITE_ROW)
    points.push_back(sqlite3_column_int64(s.get(), 0));
  check_done(db_.get(), path_, status);
  return points;
}

std::vector<PointRecord> ResultStore::records() const {
  const std::vector<std::string> columns = point_columns(identity_);
  const Statement s =
      prepare(db_.get(), path_,
              fmt::format("SELECT {} FROM points ORDER BY point", fmt::join(columns, ", ")));
  std::vector<PointRecord> records;
  const int variables = int(identity_.variables.size());
  int status = SQLITE_DONE;
  while ((status = sqlite3_step(s.get())) == SQLITE_ROW) {
    PointRecord r{.point = sqlite3_column_int64(s.get(), 0)};
    int c = 1;
    for (int j = 0; j < variables; ++j) r.swept.push_back(sqlite3_column_double(s.get(), c++));
    for (auto& scalar : r.scalars) {
      if (sqlite3_column_type(s.get(), c) != SQLITE_NULL)
        scalar = sqlite3_column_double(s.get(), c);
      ++c;
    }
    for (auto& array : r.arrays) {
      const void* data = sqlite3_column_blob(s.get(), c);
      array = doubles(data, sqlite3_column_bytes(s.get(), c));
      ++c;
    }
    r.tracked_kinds = kinds(text_column(s.get(), c++));
    r.error = text_column(s.get(), c++);
    r.seconds = sqlite3_column_double(s.get(), c);
    records.push_back(std::move(r));
  }
  check_done(db_.get(), path_, status);
  return records;
}

void ResultStore::write(const PointRecord& record) { write(std::vector<PointRecord>{record}); }

void ResultStore::write(const std::vector<PointRecord>& records) {
  sqlite3* db = db_.get();
  const std::vector<std::string> columns = point_columns(identity_);
  std::vector<std::string> marks(columns.size(), "?");
  const Statement insert = prepare(db, path_,
                                   fmt::format("INSERT INTO points ({}) VALUES ({})",
                                               fmt::join(columns, ", "), fmt::join(marks, ", ")));
  execute(db, path_, "BEGIN IMMEDIATE");
  try {
    for (const PointRecord& r : records) {
      require(r.swept.size() == identity_.variables.size(),
              "{}: point {} has {} swept values, the store {} variables", path_.string(), r.point,
              r.swept.size(), identity_.variables.size());
      sqlite3_stmt* s = insert.get();
      int c = 1;
      sqlite3_bind_int64(s, c++, r.point);
      for (const double v : r.swept) sqlite3_bind_double(s, c++, v);
      for (const auto& scalar : r.scalars) {
        if (scalar)
          sqlite3_bind_double(s, c, *scalar);
        else
          sqlite3_bind_null(s, c);
        ++c;
      }
      for (const auto& array : r.arrays) {
        const std::string bytes = blob(array);
        if (array.empty())
          sqlite3_bind_null(s, c++);
        else
          sqlite3_bind_blob(s, c++, bytes.data(), int(bytes.size()), SQLITE_TRANSIENT);
      }
      for (const std::string& kind : r.tracked_kinds)
        require(!kind.empty() && kind.find(',') == std::string::npos,
                "{}: point {}: tracked kind '{}': expected a name without a comma", path_.string(),
                r.point, kind);
      if (r.tracked_kinds.empty())
        sqlite3_bind_null(s, c++);
      else
        bind_text(db, path_, s, c++, fmt::format("{}", fmt::join(r.tracked_kinds, ",")));
      if (r.error.empty())
        sqlite3_bind_null(s, c++);
      else
        bind_text(db, path_, s, c++, r.error);
      sqlite3_bind_double(s, c, r.seconds);
      step_done(db, path_, s, fmt::format("cannot write point {}", r.point));
    }
    execute(db, path_, "COMMIT");
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace quell::sweep
