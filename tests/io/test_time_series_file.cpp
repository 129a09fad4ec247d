// read_time_series / write_time_series / write_table: one table layout (t first) in CSV, .npy and
// .mat. Oracles: the series written, for the round trips (bit for bit); a second reader of the
// same file (read_npy, read_matrices) for the layout; the variable or field each bad file must
// name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <matio.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "quell/base/error.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/npy.hpp"
#include "quell/io/time_series_file.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TimeSeries awkward_series() {
  Vector t(4);
  t << 0, 0.1, 1.0 / 3.0, 2.5e9;
  Matrix values(4, 2);
  values << -0.0, 4.9e-324, 1e300, -1.0 / 7.0, 0.30000000000000004, 7, -2, 1e-300;
  return TimeSeries(t, values, std::vector<std::string>{"u", "tip"});
}

bool same_bits(const Matrix& a, const Matrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * std::size_t(a.size())) == 0;
}

TEST(TimeSeriesFile, FormatByExtension) {
  EXPECT_EQ(time_series_format("u.npy"), TimeSeriesFormat::npy);
  EXPECT_EQ(time_series_format("dir.x/u.mat"), TimeSeriesFormat::mat);
  EXPECT_EQ(time_series_format("u.csv"), TimeSeriesFormat::csv);
  EXPECT_EQ(time_series_format("u.txt"), TimeSeriesFormat::csv);
  EXPECT_EQ(time_series_format("u"), TimeSeriesFormat::csv);
}

TEST(TimeSeriesFile, RoundTripsBitForBitInEachFormat) {
  const testing::TempDir dir;
  const TimeSeries written = awkward_series();
  for (const std::string name : {"s.csv", "s.npy", "s.mat", "s.txt"}) {
    write_time_series(dir / name, written);
    const TimeSeries read = read_time_series(dir / name);
    EXPECT_TRUE(same_bits(read.t(), written.t())) << name;
    EXPECT_TRUE(same_bits(read.values(), written.values())) << name;
    if (name == "s.npy")
      EXPECT_THAT(read.names(), ElementsAre("x1", "x2"));  // .npy holds no names
    else
      EXPECT_EQ(read.names(), written.names()) << name;
  }
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"s.csv", "s.mat", "s.npy", "s.txt"}));
}

// The layout, read by the generic readers: t first, then the channels; in .mat with `names`.
TEST(TimeSeriesFile, BinaryLayoutIsTFirst) {
  const testing::TempDir dir;
  const TimeSeries series = awkward_series();
  Matrix table(4, 3);
  table << series.t(), series.values();
  write_time_series(dir / "s.npy", series);
  EXPECT_TRUE(same_bits(read_npy(dir / "s.npy"), table));
  write_time_series(dir / "s.mat", series);
  const MatrixSet set = read_matrices(dir / "s.mat");
  EXPECT_EQ(set.size(), 1u);  // `names` is a cell array, not a matrix
  EXPECT_TRUE(same_bits(set.at("data").value, table));
}

TEST(TimeSeriesFile, MatWithoutNamesNamesChannelsByNumber) {
  const testing::TempDir dir;
  write_matrices(dir / "plain.mat", {{"data", (Matrix(2, 2) << 0, 1, 0.5, 2).finished()},
                                     {"other", Matrix::Ones(1, 1)}});
  const TimeSeries from_mat = read_time_series(dir / "plain.mat");
  EXPECT_THAT(from_mat.names(), ElementsAre("x1"));
  EXPECT_EQ(from_mat.values(), (Matrix(2, 1) << 1, 2).finished());
}

TEST(TimeSeriesFile, TablesInEachFormat) {
  const testing::TempDir dir;
  const Matrix table = (Matrix(2, 2) << 1, 10, 2, 20).finished();
  write_table(dir / "f.csv", {"f", "psd"}, table);
  std::ostringstream text;
  text << std::ifstream(dir / "f.csv").rdbuf();
  EXPECT_EQ(text.str(), "f,psd\n1,10\n2,20\n");
  write_table(dir / "f.npy", {"f", "psd"}, table);
  EXPECT_EQ(read_npy(dir / "f.npy"), table);
  write_table(dir / "f.mat", {"f", "psd"}, table);
  EXPECT_EQ(read_matrices(dir / "f.mat").at("data").value, table);
  for (const std::string name : {"x.csv", "x.npy", "x.mat"})
    EXPECT_THAT([&] { write_table(dir / name, {"f"}, table); },
                ThrowsMessage<InvalidArgument>(HasSubstr("1 column names for 2 columns")));
}

void expect_series_error(const std::filesystem::path& file, const std::string& message) {
  EXPECT_THAT([&] { read_time_series(file); },
              ThrowsMessage<FileError>(HasSubstr(file.string() + message)));
}

TEST(TimeSeriesFileErrors, EachNamesTheVariable) {
  const testing::TempDir dir;
  write_matrices(dir / "none.mat", {{"y", Matrix::Ones(2, 2)}});
  expect_series_error(dir / "none.mat",
                      ": missing variable 'data' (a time series needs 'data', samples × (1 + "
                      "channels) with t first, and optionally 'names')");
  write_matrices(dir / "empty.mat", {{"data", Matrix(0, 3)}});
  expect_series_error(dir / "empty.mat", ": 'data' is 0×3, expected samples × (1 + channels)");
  write_npy(dir / "flat.npy", Matrix(3, 0));
  expect_series_error(dir / "flat.npy", ": .npy data: 'shape' (3, 0) has no column t");
  write_npy(dir / "back.npy", (Matrix(2, 2) << 1, 5, 0, 6).finished());
  expect_series_error(dir / "back.npy", ": time series: t must increase strictly");
  write_npy(dir / "nan.npy", (Matrix(2, 2) << 0, 5, 1, std::nan("")).finished());
  expect_series_error(dir / "nan.npy", ": time series:");
}

// `data` and the cell array `names` written by matio itself, as MATLAB's
// save('s.mat', 'data', 'names') would: the oracle of the .mat layout.
void write_mat_by_hand(const std::filesystem::path& path, const Matrix& data,
                       const std::vector<std::string>& names) {
  mat_t* file = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(file, nullptr);
  std::size_t dims[2] = {std::size_t(data.rows()), std::size_t(data.cols())};
  matvar_t* matrix = Mat_VarCreate("data", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                   const_cast<double*>(data.data()), MAT_F_DONT_COPY_DATA);
  ASSERT_EQ(Mat_VarWrite(file, matrix, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(matrix);
  std::size_t cell_dims[2] = {1, names.size()};
  matvar_t* cell = Mat_VarCreate("names", MAT_C_CELL, MAT_T_CELL, 2, cell_dims, nullptr, 0);
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::size_t text_dims[2] = {1, names[k].size()};
    Mat_VarSetCell(cell, int(k),
                   Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, text_dims,
                                 const_cast<char*>(names[k].data()), 0));
  }
  ASSERT_EQ(Mat_VarWrite(file, cell, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(cell);
  Mat_Close(file);
}

TEST(TimeSeriesFile, ReadsMatWrittenByMatio) {
  const testing::TempDir dir;
  write_mat_by_hand(dir / "s.mat", (Matrix(2, 3) << 0, 1, 2, 0.5, 3, 4).finished(),
                    {"t", "force", "tip"});
  const TimeSeries series = read_time_series(dir / "s.mat");
  EXPECT_THAT(series.names(), ElementsAre("force", "tip"));
  EXPECT_EQ(series.t(), (Vector(2) << 0, 0.5).finished());
  EXPECT_EQ(series.values(), (Matrix(2, 2) << 1, 2, 3, 4).finished());
}

TEST(TimeSeriesFileErrors, MatNamesMustFitData) {
  const testing::TempDir dir;
  write_mat_by_hand(dir / "short.mat", Matrix::Zero(1, 3), {"t", "a"});
  expect_series_error(dir / "short.mat",
                      ": 'names' has 2 entries, expected 3 (one per column of 'data')");
  write_mat_by_hand(dir / "time.mat", Matrix::Zero(1, 2), {"time", "a"});
  expect_series_error(dir / "time.mat", ": 'names' starts with 'time', expected 't'");
}

}  // namespace
}  // namespace quell
