// read_csv / write_csv. Oracles: the numbers typed into each CSV text; the series written, for
// the round trip (bit for bit); the line and column each bad input must report.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "quell/base/error.hpp"
#include "quell/io/csv.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Csv, ReadsHeaderAndRowsWithCrlfAndTrailingBlankLines) {
  const testing::TempDir dir;
  const auto file = dir.write("s.csv", "t,u1,y\r\n0,1.5,-2\r\n0.5, 2e-3 ,+3\r\n\r\n\n");
  const TimeSeries series = read_csv(file);
  EXPECT_THAT(series.names(), ElementsAre("u1", "y"));
  EXPECT_EQ(series.t(), (Vector(2) << 0, 0.5).finished());
  EXPECT_EQ(series.values(), (Matrix(2, 2) << 1.5, -2, 2e-3, 3).finished());
}

TEST(Csv, RoundTripIsBitExact) {
  const testing::TempDir dir;
  Vector t(3);
  t << 0, 0.1, 1.0 / 3.0;
  Matrix values(3, 2);
  values << 2.5e9, -0.0, 4.9e-324, 1e300, -1.0 / 7.0, 0.30000000000000004;
  const TimeSeries written(t, values, std::vector<std::string>{"u", "y"});
  write_csv(dir / "s.csv", written);
  const TimeSeries read = read_csv(dir / "s.csv");
  EXPECT_EQ(read.names(), written.names());
  for (Eigen::Index k = 0; k < 3; ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(read.t()(k)), std::bit_cast<std::uint64_t>(t(k)));
    for (Eigen::Index j = 0; j < 2; ++j)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(read.values()(k, j)),
                std::bit_cast<std::uint64_t>(values(k, j)));
  }
  EXPECT_EQ(dir.entries(), std::set<std::string>{"s.csv"});
}

// A series long enough to be printed and parsed by two threads (more than 2¹⁶ rows, and a
// row count that splits into neither equal halves nor whole chunks). Oracle: the round trip is
// bit exact and keeps the order of the rows; a bad field in the second half of the file is
// reported on its own line (k + 2: the header is line 1).
TEST(Csv, LongSeriesRoundTripsThroughBothThreads) {
  const testing::TempDir dir;
  constexpr Eigen::Index kRows = 100'003;
  const Vector t = Vector::LinSpaced(kRows, 0.0, 1.0);
  Matrix values(kRows, 2);
  for (Eigen::Index k = 0; k < kRows; ++k) {
    values(k, 0) = std::sin(0.37 * double(k)) * std::pow(10.0, double(k % 41) - 20.0);
    values(k, 1) = -double(k) / 3.0;
  }
  write_csv(dir / "long.csv", TimeSeries(t, values, std::vector<std::string>{"a", "b"}));
  const TimeSeries read = read_csv(dir / "long.csv");
  ASSERT_EQ(read.samples(), kRows);
  for (Eigen::Index k = 0; k < kRows; ++k) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(read.t()(k)), std::bit_cast<std::uint64_t>(t(k)));
    for (Eigen::Index j = 0; j < 2; ++j)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(read.values()(k, j)),
                std::bit_cast<std::uint64_t>(values(k, j)))
          << "row " << k;
  }
  std::ostringstream text;
  text << std::ifstream(dir / "long.csv").rdbuf();
  std::string corrupted = text.str();
  constexpr Eigen::Index kBadRow = 90'000;
  std::size_t at = 0;
  for (Eigen::Index line = 0; line < kBadRow + 1; ++line) at = corrupted.find('\n', at) + 1;
  corrupted.insert(corrupted.find(',', at) + 1, "x");
  const auto file = dir.write("bad.csv", corrupted);
  EXPECT_THAT([&] { read_csv(file); },
              ThrowsMessage<FileError>(HasSubstr(fmt::format(":{}: column 'a'", kBadRow + 2))));
}

TEST(Csv, WritesHeaderThenRows) {
  const testing::TempDir dir;
  // Oracle: the shortest decimal texts that round to these doubles (0.1 + 0.2 is the double
  // after 0.3; the smallest normal double needs all 17 digits, the longest text there is).
  write_csv(dir / "s.csv", {"t", "a"},
            (Matrix(3, 2) << 0, 0.1, 1, 0.1 + 0.2, 2, -2.2250738585072014e-308).finished());
  std::ostringstream text;
  text << std::ifstream(dir / "s.csv").rdbuf();
  EXPECT_EQ(text.str(), "t,a\n0,0.1\n1,0.30000000000000004\n2,-2.2250738585072014e-308\n");
  EXPECT_THROW(write_csv(dir / "x.csv", {"t"}, Matrix::Zero(1, 2)), InvalidArgument);
  EXPECT_THROW(write_csv(dir / "x.csv", {"t", "a,b"}, Matrix::Zero(1, 2)), InvalidArgument);
}

// The text std::to_chars gives a row (the writer's contract), built row by row on one thread.
std::string rows_by_to_chars(const Vector& t, const Matrix& values) {
  std::string text = "t,a,b,c\n";
  char number[32];
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    text.append(number, std::to_chars(number, number + sizeof number, t(k)).ptr);
    for (Eigen::Index j = 0; j < values.cols(); ++j) {
      text += ',';
      text.append(number, std::to_chars(number, number + sizeof number, values(k, j)).ptr);
    }
    text += '\n';
  }
  return text;
}

// A series long enough for both threads and 19 chunks of rows, the last one short. Oracle: the
// file is, byte for byte, the header and each row as std::to_chars prints its numbers, one row
// after the other (pieces written out of turn or at a wrong place would show).
TEST(Csv, LongSeriesTextIsToCharsRowByRow) {
  const testing::TempDir dir;
  constexpr Eigen::Index kRows = 150'001;
  const Vector t = Vector::LinSpaced(kRows, 0.0, double(kRows - 1)) * 1e-4;
  Matrix values(kRows, 3);
  for (Eigen::Index k = 0; k < kRows; ++k) {
    values(k, 0) = std::sin(0.37 * double(k)) * std::pow(10.0, double(k % 41) - 20.0);
    values(k, 1) = -double(k) / 3.0;
    values(k, 2) = double(k % 7) * 1e3;  // integers with trailing zeros
  }
  write_csv(dir / "long.csv", TimeSeries(t, values, std::vector<std::string>{"a", "b", "c"}));
  std::ostringstream text;
  text << std::ifstream(dir / "long.csv", std::ios::binary).rdbuf();
  const std::string expected = rows_by_to_chars(t, values);
  ASSERT_EQ(text.str().size(), expected.size());
  EXPECT_TRUE(text.str() == expected);
}

// A file read by two threads (over 4 MB), split where its bytes halve, with CRLF and LF line ends,
// blanks around fields, leading '+' signs and no line break after its last row, or trailing blank
// lines. Oracle: the numbers the text was printed from (%.17g reads back exactly), in order; a bad
// field in the rows on either side of the split, and in the last row, is reported on its own line
// (row k on line k + 2).
TEST(Csv, TwoThreadReadOfDecoratedRowsMatchesTheirNumbers) {
  const testing::TempDir dir;
  constexpr Eigen::Index kRows = 70'000;
  const auto y1 = [](Eigen::Index k) { return std::sin(double(k)) * 1e-3; };
  const auto y2 = [](Eigen::Index k) { return std::exp(double(k % 50)); };
  std::vector<std::size_t> row_start;
  std::string rows = "t, y1 ,y2\r\n";
  for (Eigen::Index k = 0; k < kRows; ++k) {
    row_start.push_back(rows.size());
    rows += fmt::format("{}{} ,{:.17g}, +{:.17g}{}", k % 3 == 0 ? " " : "", double(k) * 0.5, y1(k),
                        y2(k), std::string(std::size_t(k % 5) * 8, ' '));
    if (k + 1 < kRows) rows += k % 2 == 0 ? "\r\n" : "\n";
  }
  ASSERT_GT(rows.size(), std::size_t{1} << 22);
  for (const std::string& text : {rows, rows + "  \r\n\n"}) {
    const TimeSeries read = read_csv(dir.write("decorated.csv", text));
    ASSERT_EQ(read.samples(), kRows);
    for (Eigen::Index k = 0; k < kRows; ++k) {
      ASSERT_EQ(read.t()(k), double(k) * 0.5);
      ASSERT_EQ(read.values()(k, 0), y1(k)) << "row " << k;
      ASSERT_EQ(read.values()(k, 1), y2(k)) << "row " << k;
    }
  }
  // The row that holds the middle byte of the data (the first part's last), the next one (the
  // second part's first) and the last row.
  const std::size_t middle = row_start[0] + (rows.size() - row_start[0]) / 2;
  const Eigen::Index middle_row =
      std::upper_bound(row_start.begin(), row_start.end(), middle) - row_start.begin() - 1;
  for (const Eigen::Index row : {middle_row, middle_row + 1, kRows - 1}) {
    std::string corrupted = rows;
    corrupted.insert(corrupted.find(',', row_start[std::size_t(row)]) + 1, "x");
    const auto file = dir.write("bad.csv", corrupted);
    EXPECT_THAT([&] { read_csv(file); },
                ThrowsMessage<FileError>(HasSubstr(fmt::format(":{}: column 'y1'", row + 2))))
        << "row " << row;
  }
}

void expect_csv_error(const testing::TempDir& dir, const std::string& text,
                      const std::string& message) {
  const auto file = dir.write("bad.csv", text);
  EXPECT_THAT([&] { read_csv(file); }, ThrowsMessage<FileError>(HasSubstr(file.string() + message)))
      << text;
}

TEST(CsvErrors, EachNamesLineAndColumn) {
  const testing::TempDir dir;
  expect_csv_error(dir, "", ": no data rows");
  expect_csv_error(dir, "t,y\n", ": no data rows");
  expect_csv_error(dir, "time,y\n0,1\n", ":1: first column must be 't', got 'time'");
  expect_csv_error(dir, "t,y,z\n0,1,2\n1,2\n", ":3: expected 3 fields, got 2");
  expect_csv_error(dir, "t,y,z\n0,1,2\n1,2,3,4\n", ":3: expected 3 fields, got 4");
  expect_csv_error(dir, "t,y\n0,1\n1,1.5x\n", ":3: column 'y': '1.5x' is not a number");
  expect_csv_error(dir, "t,y\n0,\n", ":2: column 'y': '' is not a number");
  expect_csv_error(dir, "t,y\n0,inf\n", ":2: column 'y': 'inf' is not a finite number");
  expect_csv_error(dir, "t,y\nnan,1\n", ":2: column 't': 'nan' is not a finite number");
  expect_csv_error(dir, "t,y\n0,1\n\n1,2\n", ":3: expected 2 fields, got 1");
  expect_csv_error(dir, "t,\n0,1\n", ":1: column 2 has an empty name");
  expect_csv_error(dir, "t,y\n0,1\n1,2\n1,3\n", ": time series: t must increase strictly");
  expect_csv_error(dir, "", "");  // keeps the file name first
}

TEST(CsvErrors, MissingFile) {
  const testing::TempDir dir;
  EXPECT_THAT([&] { read_csv(dir / "none.csv"); },
              ThrowsMessage<FileError>(HasSubstr("none.csv: cannot open (No such file")));
}

}  // namespace
}  // namespace quell
