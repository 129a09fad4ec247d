// Tests of the result store, its CSV export and the merge of shards. Oracles: records written
// and read back exactly (doubles bit for bit, NULLs, BLOBs, text), the IEEE 754 bytes of 1.0 and
// −2.5 read straight from SQLite (the documented layout), CSV texts written out by hand, and the
// merged shards against the store of the whole grid.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <limits>

#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/sweep/csv_export.hpp"
#include "quell/sweep/merge_stores.hpp"
#include "quell/sweep/result_store.hpp"
#include "quell/sweep/shard.hpp"
#include "quell_test/temp_dir.hpp"
#include "thrown_message.hpp"

namespace quell::sweep {
namespace {

using testing::thrown_message;

StoreIdentity store_identity(std::string shard = "") {
  return {.case_file = "case.yaml",
          .case_hash = "0123456789abcdef",
          .grid = "model.zeta=0.01,0.02,0.03 × controller.r=1,10",
          .variables = {"model.zeta", "controller.r"},
          .points = 6,
          .shard = std::move(shard)};
}

// A record whose every field differs from point to point.
PointRecord sample_record(std::int64_t point) {
  PointRecord r{.point = point,
                .swept = {0.01 * double(point / 2 + 1), point % 2 == 0 ? 1.0 : 10.0},
                .seconds = 0.5};
  r.scalars[0] = 20;
  r.scalars[6] = point % 2 == 0 ? 1.0 : 0.0;
  r.scalars[7] = -1.0 / 3.0 * double(point + 1);
  r.scalars[11] = std::numeric_limits<double>::infinity();
  r.arrays[0] = {8.15, 51.07, 142.9 + double(point)};
  if (point == 3) r.error = "case.yaml: controller: no stabilizing solution, \"care\" failed";
  return r;
}

void expect_same_record(const PointRecord& a, const PointRecord& b) {
  EXPECT_EQ(a.point, b.point);
  EXPECT_EQ(a.swept, b.swept);
  EXPECT_EQ(a.scalars, b.scalars);
  EXPECT_EQ(a.arrays, b.arrays);
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.seconds, b.seconds);
}

TEST(ResultStore, RecordsReadBackExactly) {
  const testing::TempDir dir;
  const auto path = dir / "out.db";
  {
    ResultStore store = ResultStore::create(path, store_identity());
    store.write(sample_record(3));
    store.write({sample_record(0), sample_record(5)});
  }
  const ResultStore store = ResultStore::open(path);
  EXPECT_EQ(store.identity().case_hash, "0123456789abcdef");
  EXPECT_EQ(store.identity().grid, store_identity().grid);
  EXPECT_EQ(store.identity().variables, store_identity().variables);
  EXPECT_EQ(store.identity().points, 6);
  EXPECT_EQ(store.completed(), (std::vector<std::int64_t>{0, 3, 5}));
  const std::vector<PointRecord> records = store.records();
  ASSERT_EQ(records.size(), 3u);
  expect_same_record(records[0], sample_record(0));
  expect_same_record(records[1], sample_record(3));
  expect_same_record(records[2], sample_record(5));
}

TEST(ResultStore, ArraysAreLittleEndianDoubles) {
  const testing::TempDir dir;
  const auto path = dir / "out.db";
  PointRecord r = sample_record(0);
  r.arrays[1] = {1.0, -2.5};
  ResultStore::create(path, store_identity()).write(r);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(
      sqlite3_prepare_v2(db, "SELECT hsv, \"model.zeta\", gamma FROM points", -1, &s, nullptr),
      SQLITE_OK);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  // IEEE 754 binary64: 1.0 = 0x3FF0000000000000, −2.5 = 0xC004000000000000, low byte first.
  const std::vector<unsigned char> expected{0, 0, 0, 0, 0, 0, 0xf0, 0x3f,
                                            0, 0, 0, 0, 0, 0, 0x04, 0xc0};
  const auto* bytes = static_cast<const unsigned char*>(sqlite3_column_blob(s, 0));
  EXPECT_EQ(std::vector<unsigned char>(bytes, bytes + sqlite3_column_bytes(s, 0)), expected);
  EXPECT_EQ(sqlite3_column_double(s, 1), 0.01);
  EXPECT_EQ(sqlite3_column_type(s, 2), SQLITE_NULL);  // no γ: an LQG case
  sqlite3_finalize(s);
  sqlite3_close(db);
}

TEST(ResultStore, RefusesWhatWouldMixTwoSweeps) {
  const testing::TempDir dir;
  const auto path = dir / "out.db";
  ResultStore store = ResultStore::create(path, store_identity());
  store.write(sample_record(1));
  EXPECT_EQ(thrown_message<FileError>([&] { (void)ResultStore::create(path, store_identity()); }),
            path.string() + ": exists already (the result store)");
  EXPECT_NE(thrown_message<FileError>([&] {
              store.write(sample_record(1));
            }).find(": cannot write point 1: UNIQUE constraint failed"),
            std::string::npos);
  StoreIdentity other_case = store_identity();
  other_case.case_hash = "fedcba9876543210";
  EXPECT_EQ(thrown_message<InvalidArgument>(
                [&] { check_same_sweep(path, store_identity(), other_case); }),
            path.string() +
                ": a store of another case (case.yaml, hash 0123456789abcdef; this case's hash is "
                "fedcba9876543210): not resumed");
  StoreIdentity other_grid = store_identity();
  other_grid.grid = "model.zeta=0.01,0.02";
  EXPECT_EQ(thrown_message<InvalidArgument>(
                [&] { check_same_sweep(path, store_identity(), other_grid); }),
            path.string() + ": a store of another grid (" + store_identity().grid +
                "; this sweep's is model.zeta=0.01,0.02): not resumed");
  EXPECT_EQ(thrown_message<InvalidArgument>(
                [&] { check_same_sweep(path, store_identity(), store_identity("0/2")); }),
            path.string() + ": a store of the whole grid, not of shard 0/2: not resumed");
  const auto text = dir.write("not.db", "just text, not SQLite");
  EXPECT_NE(thrown_message<FileError>([&] { (void)ResultStore::open(text); }).find("not.db: "),
            std::string::npos);
  EXPECT_EQ(thrown_message<FileError>([&] { (void)ResultStore::open(dir / "none.db"); }),
            (dir / "none.db").string() + ": no such result store");
}

// The tracked modes' kinds (format 3): read back as written, exported as text columns after the
// arrays (the CSV written out by hand), a kind with a comma refused and nothing written.
TEST(ResultStore, TrackedKindsReadBackAndExportAsText) {
  const testing::TempDir dir;
  const auto path = dir / "out.db";
  PointRecord a = sample_record(0), b = sample_record(1);
  a.tracked_kinds = {"rigid", "vertical", "ball_screw"};
  b.tracked_kinds = {"lateral"};
  {
    ResultStore store = ResultStore::create(path, store_identity());
    store.write({a, b});
    PointRecord bad = sample_record(2);
    bad.tracked_kinds = {"a,b"};
    EXPECT_EQ(thrown_message<InvalidArgument>([&] { store.write(bad); }),
              path.string() + ": point 2: tracked kind 'a,b': expected a name without a comma");
  }
  const std::vector<PointRecord> records = ResultStore::open(path).records();
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].tracked_kinds, a.tracked_kinds);
  EXPECT_EQ(records[1].tracked_kinds, b.tracked_kinds);
  PointRecord c{.point = 0, .swept = {1.0}}, d{.point = 1, .swept = {2.0}};
  c.tracked_kinds = {"vertical", "ball_screw"};
  d.tracked_kinds = {"lateral"};
  const std::string csv = csv_table({"q2"}, {c, d});
  const std::string empty_scalars(kScalarColumns.size(), ',');
  EXPECT_EQ(csv.substr(csv.find("monte_carlo_stable_fraction,")),
            "monte_carlo_stable_fraction,tracked_kinds[1],tracked_kinds[2],error\n"
            "1" +
                empty_scalars +
                ",vertical,ball_screw,\n"
                "2" +
                empty_scalars + ",lateral,,\n");
}

// A store edited or damaged outside quell: a point count that is not a number (std::stoll's
// exception before), and the file cut in half (a read that fails mid-way must not pass for the
// end of the rows). Both a FileError naming the file.
TEST(ResultStore, ACorruptedStoreIsAFileError) {
  const testing::TempDir dir;
  const auto path = dir / "out.db";
  {
    ResultStore store = ResultStore::create(path, store_identity());
    for (std::int64_t k = 0; k < 6; ++k) store.write(sample_record(k));
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE sweep SET value = 'many' WHERE key = 'points'", nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  EXPECT_EQ(thrown_message<FileError>([&] { (void)ResultStore::open(path); }),
            path.string() + ": the store's point count 'many' is not a count");
  const auto cut = dir.write("cut.db", read_text_file(path).substr(0, 2048));
  EXPECT_NE(thrown_message<FileError>([&] {
              const ResultStore store = ResultStore::open(cut);
              (void)store.records();
            }).find("cut.db: "),
            std::string::npos);
}

TEST(CsvExport, OneRowPerPointSortedBySweptValues) {
  PointRecord a{.point = 7, .swept = {0.5, 2}};
  a.scalars[0] = 3;
  a.scalars[11] = std::numeric_limits<double>::infinity();
  a.arrays[0] = {1.5, 2.25};
  PointRecord b{.point = 2, .swept = {0.25, 10}, .error = "x: a, \"b\""};
  b.arrays[0] = {0.1};
  b.arrays[1] = {1e-300};
  const std::string csv = csv_table({"model.zeta", "controller.r"}, {a, b});
  EXPECT_EQ(csv,
            "model.zeta,controller.r,modes,full_states,reduced_states,reduction_error_bound,"
            "controller_states,gamma,stable_on_full,worst_pole_margin,fcl_hinf_db,reduction_db,"
            "peak_ratio,peak_closed,peak_effort,rms_open,rms_closed,hardware_peak,"
            "hardware_peak_applied,hardware_diverged,robust_margin_lower,robust_margin_upper,"
            "monte_carlo_stable_fraction,frequencies_hz[1],frequencies_hz[2],hsv[1],"
            "error\n"
            "0.25,10" +
                std::string(kScalarColumns.size(), ',') +
                ",0.1,,1e-300,\"x: a, \"\"b\"\"\"\n"
                "0.5,2,3,,,,,,,,,,,inf,,,,,,,,,,1.5,2.25,,\n");
}

TEST(MergeStores, ShardsMergeIntoTheWholeGrid) {
  const testing::TempDir dir;
  const auto whole = dir / "whole.db";
  {
    ResultStore store = ResultStore::create(whole, store_identity());
    for (std::int64_t k = 0; k < 6; ++k) store.write(sample_record(k));
  }
  std::vector<std::filesystem::path> parts;
  for (std::int64_t i = 0; i < 2; ++i) {
    const Shard shard{.index = i, .count = 2};
    parts.push_back(dir / fmt::format("part{}.db", i));
    ResultStore store = ResultStore::create(parts.back(), store_identity(shard_text(shard)));
    for (const std::int64_t k : shard_points(shard, 6)) store.write(sample_record(k));
  }
  const MergeSummary summary = merge_stores(parts, dir / "merged.db");
  EXPECT_EQ(summary.points, 6);
  EXPECT_EQ(summary.merged, 6);
  EXPECT_TRUE(summary.missing.empty());
  const ResultStore merged = ResultStore::open(dir / "merged.db");
  EXPECT_EQ(merged.identity().shard, "");
  EXPECT_EQ(csv_table(merged.identity().variables, merged.records()),
            csv_table(store_identity().variables, ResultStore::open(whole).records()));

  // one part alone: the other shard's points are missing
  const MergeSummary half = merge_stores({parts[0]}, dir / "half.db");
  EXPECT_EQ(half.merged, 3);
  EXPECT_EQ(half.missing, (std::vector<std::int64_t>{1, 3, 5}));
  // a part given twice, a part of another case, an existing output
  EXPECT_EQ(thrown_message<InvalidArgument>([&] {
              (void)merge_stores({parts[0], parts[0]}, dir / "twice.db");
            }),
            "sweep merge: point 0 is in both " + parts[0].string() + " and " + parts[0].string());
  EXPECT_FALSE(std::filesystem::exists(dir / "twice.db"));
  StoreIdentity other = store_identity();
  other.case_hash = "ffffffffffffffff";
  (void)ResultStore::create(dir / "other.db", other);
  EXPECT_NE(thrown_message<InvalidArgument>([&] {
              (void)merge_stores({parts[0], dir / "other.db"}, dir / "mixed.db");
            }).find("a store of another case"),
            std::string::npos);
  EXPECT_EQ(thrown_message<FileError>([&] { (void)merge_stores(parts, dir / "merged.db"); }),
            (dir / "merged.db").string() + ": exists already (the merged store)");
}

}  // namespace
}  // namespace quell::sweep
