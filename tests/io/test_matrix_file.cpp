// read_matrices / write_matrices. Oracles: the values written by hand into each JSON text; the
// values GNU Octave saved in the fixtures (tests/io/data/README.md); the matrices written, for
// round trips.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <matio.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

const fs::path data_dir = QUELL_IO_TEST_DATA;

Matrix matrix(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> row_major) {
  Matrix M(rows, cols);
  auto value = row_major.begin();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) M(i, j) = *value++;
  return M;
}

using quell::testing::same_bits;

// --- JSON ------------------------------------------------------------------------------------

TEST(JsonMatrices, ShapesOfNumbersRowsAndFlatLists) {
  const testing::TempDir dir;
  const auto file = dir.write("m.json", R"({"M": [[1, 2, 3], [4, 5, 6]], "v": [1, 2], "x": 3,
                                            "e": [], "z": [[], []]})");
  const MatrixSet set = read_matrices(file);
  EXPECT_EQ(set.at("M").value, matrix(2, 3, {1, 2, 3, 4, 5, 6}));
  EXPECT_FALSE(set.at("M").flat);
  EXPECT_EQ(set.at("v").value, matrix(2, 1, {1, 2}));
  EXPECT_TRUE(set.at("v").flat);
  EXPECT_EQ(set.at("x").value, matrix(1, 1, {3}));
  EXPECT_FALSE(set.at("x").flat);
  EXPECT_EQ(set.at("e").value.rows(), 0);
  EXPECT_EQ(set.at("e").value.cols(), 0);
  EXPECT_EQ(set.at("z").value.rows(), 2);
  EXPECT_EQ(set.at("z").value.cols(), 0);
}

TEST(JsonMatrices, NonFiniteStringsAreNumbers) {
  const testing::TempDir dir;
  const auto file = dir.write("m.json", R"({"M": [["inf", 1], ["-inf", "nan"]], "Ts": "inf"})");
  const MatrixSet set = read_matrices(file);
  const Matrix& M = set.at("M").value;
  EXPECT_EQ(M(0, 0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(M(1, 0), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(M(1, 1)));
  EXPECT_EQ(set.at("Ts").value(0, 0), std::numeric_limits<double>::infinity());
}

TEST(JsonMatrices, NonNumericMembersAreSkipped) {
  const testing::TempDir dir;
  const auto file = dir.write("m.json", R"({"InputName": ["u", "v"], "title": "beam",
      "meta": {"a": 1}, "ok": true, "none": null, "structs": [{"a": 1}], "A": 1})");
  const MatrixSet set = read_matrices(file);
  EXPECT_EQ(set.size(), 1u);
  EXPECT_TRUE(set.contains("A"));
}

TEST(JsonMatrices, RaggedRowsNameVariableAndRow) {
  const testing::TempDir dir;
  const auto file = dir.write("m.json", R"({"A": [[1, 2], [3]]})");
  EXPECT_THAT([&] { read_matrices(file); },
              ThrowsMessage<FileError>(AllOf(HasSubstr(file.string()), HasSubstr("'A'"),
                                             HasSubstr("row 2 has 1 entries, expected 2"))));
}

TEST(JsonMatrices, NonNumberInsideArrayNamesEntry) {
  const testing::TempDir dir;
  const auto nested = dir.write("n.json", R"({"B": [[1, 2], [3, "x"]]})");
  EXPECT_THAT([&] { read_matrices(nested); },
              ThrowsMessage<FileError>(
                  AllOf(HasSubstr("'B'"), HasSubstr("entry (2,2) is \"x\", expected a number"))));
  const auto flat = dir.write("f.json", R"({"C": [1, true]})");
  EXPECT_THAT([&] { read_matrices(flat); },
              ThrowsMessage<FileError>(
                  AllOf(HasSubstr("'C'"), HasSubstr("entry 2 is true, expected a number"))));
  const auto mixed = dir.write("x.json", R"({"D": [1, [2]]})");
  EXPECT_THAT([&] { read_matrices(mixed); },
              ThrowsMessage<FileError>(AllOf(HasSubstr("'D'"), HasSubstr("element 2"))));
}

TEST(JsonMatrices, SyntaxErrorGivesLineAndColumn) {
  const testing::TempDir dir;
  // The stray ']' is on line 4, column 14.
  const auto file =
      dir.write("m.json", "{\n  \"A\": [[1, 2],\n        [3, 4]],\n  \"B\": [1, 2,]\n}");
  EXPECT_THAT([&] { read_matrices(file); },
              ThrowsMessage<FileError>(HasSubstr(file.string() + ":4:14: JSON syntax error")));
}

// A number beyond double's range is a bad file, not an internal error (nlohmann throws
// out_of_range, not parse_error, for it).
TEST(JsonMatrices, NumberOverflowNamesTheFile) {
  const testing::TempDir dir;
  const auto file = dir.write("big.json", R"({"A": [[1e999]]})");
  EXPECT_THAT([&] { read_matrices(file); },
              ThrowsMessage<FileError>(AllOf(HasSubstr(file.string()),
                                             HasSubstr("number overflow parsing '1e999'"),
                                             HasSubstr("expected finite numbers"))));
}

TEST(JsonMatrices, TopLevelMustBeAnObject) {
  const testing::TempDir dir;
  const auto file = dir.write("m.json", "[[1, 2]]");
  EXPECT_THAT([&] { read_matrices(file); },
              ThrowsMessage<FileError>(HasSubstr("expected a JSON object")));
}

TEST(JsonMatrices, RoundTripIsExact) {
  const testing::TempDir dir;
  const std::map<std::string, Matrix> written{
      {"M", matrix(2, 2, {0.1, 1.0 / 3.0, -0.0, 2.5e9})},
      {"x", matrix(1, 1, {5e-324})},
      {"inf", matrix(1, 2, {std::numeric_limits<double>::infinity(), 1})}};
  write_matrices(dir / "m.json", written);
  const MatrixSet read = read_matrices(dir / "m.json");
  ASSERT_EQ(read.size(), written.size());
  for (const auto& [name, M] : written) EXPECT_TRUE(same_bits(read.at(name).value, M)) << name;
}

// --- files and extensions --------------------------------------------------------------------

TEST(MatrixFiles, MissingFileCannotOpen) {
  const testing::TempDir dir;
  for (const char* name : {"none.json", "none.mat"})
    EXPECT_THAT([&] { read_matrices(dir / name); },
                ThrowsMessage<FileError>(
                    AllOf(HasSubstr((dir / name).string()), HasSubstr("cannot open"))));
}

TEST(MatrixFiles, UnsupportedExtension) {
  const testing::TempDir dir;
  const auto file = dir.write("m.txt", "{}");
  EXPECT_THAT([&] { read_matrices(file); },
              ThrowsMessage<FileError>(HasSubstr(
                  file.string() + ": unsupported extension '.txt' (expected .mat or .json)")));
  EXPECT_THROW(write_matrices(dir / "out.csv", {}), FileError);
  EXPECT_EQ(dir.entries(), std::set<std::string>{"m.txt"});  // nothing written
}

TEST(MatrixFiles, RequireMatrixListsWhatIsThere) {
  const testing::TempDir dir;
  const auto file = dir.write("m.json", R"({"B": 1, "C": 2})");
  const MatrixSet set = read_matrices(file);
  EXPECT_THAT([&] { require_matrix(set, "A", file); },
              ThrowsMessage<FileError>(HasSubstr("missing variable 'A' (it holds B, C)")));
  EXPECT_EQ(require_matrix(set, "B", file).value(0, 0), 1.0);
}

// --- MAT files -------------------------------------------------------------------------------

// The values of tests/io/data/README.md, saved by Octave 7.3.
void expect_octave_system(const MatrixSet& set) {
  EXPECT_EQ(set.at("A").value, matrix(3, 3, {0, 1, 0, -4, -0.4, 0, 0, 0, -2.5}));
  EXPECT_EQ(set.at("B").value, matrix(3, 1, {0, 1, 0.5}));
  EXPECT_EQ(set.at("C").value, matrix(1, 3, {1, 0, -1}));
  EXPECT_EQ(set.at("D").value, matrix(1, 1, {0.25}));
  EXPECT_EQ(set.at("gain").value, matrix(1, 1, {3}));
  EXPECT_FALSE(set.contains("note"));  // a string
  EXPECT_FALSE(set.contains("meta"));  // a struct
}

TEST(MatFiles, OctaveV7Fixture) {
  const MatrixSet set = read_matrices(data_dir / "octave_sys_v7.mat");
  expect_octave_system(set);
  EXPECT_EQ(set.at("k8").value, matrix(2, 2, {1, -2, 3, 4}));  // int8
  EXPECT_EQ(set.at("s32").value, matrix(1, 2, {0.5, 1.5}));    // single
  EXPECT_EQ(set.at("flag").value, matrix(1, 3, {1, 0, 1}));    // logical
  EXPECT_EQ(set.at("S").value, matrix(2, 2, {1, 0, 0, 2}));    // sparse, made dense
  EXPECT_FALSE(set.contains("z"));                             // complex
  EXPECT_FALSE(set.contains("InputName"));                     // a cell of strings
}

TEST(MatFiles, OctaveV6Fixture) {
  expect_octave_system(read_matrices(data_dir / "octave_sys_v6.mat"));
}

TEST(MatFiles, RoundTripIsExact) {
  const testing::TempDir dir;
  const std::map<std::string, Matrix> written{
      {"M", matrix(2, 3, {0.1, 1.0 / 3.0, -0.0, 2.5e9, 5e-324, -1e300})},
      {"empty", Matrix(0, 0)},
      {"tall", Matrix(3, 0)},
      {"x", matrix(1, 1, {std::numeric_limits<double>::infinity()})}};
  write_matrices(dir / "m.mat", written);
  const MatrixSet read = read_matrices(dir / "m.mat");
  ASSERT_EQ(read.size(), written.size());
  for (const auto& [name, M] : written) {
    EXPECT_TRUE(same_bits(read.at(name).value, M)) << name;
    EXPECT_FALSE(read.at(name).flat) << name;
  }
}

TEST(MatFiles, NotAMatFile) {
  const testing::TempDir dir;
  const auto file = dir.write("m.mat", "this is text, not a MAT file\n");
  EXPECT_THAT(
      [&] { read_matrices(file); },
      ThrowsMessage<FileError>(AllOf(HasSubstr(file.string()), HasSubstr("not a MAT file"))));
}

TEST(MatFiles, TruncatedFile) {
  const testing::TempDir dir;
  std::ostringstream bytes;
  bytes << std::ifstream(data_dir / "octave_sys_v6.mat", std::ios::binary).rdbuf();
  const std::string full = bytes.str();
  ASSERT_GT(full.size(), 300u);
  const auto file = dir.write("cut.mat", full.substr(0, 300));  // inside the variables
  EXPECT_THAT([&] { read_matrices(file); }, ThrowsMessage<FileError>(HasSubstr(file.string())));
}

TEST(MatFiles, CorruptCompressedVariable) {
  // The first variable of the v7 fixture is a zlib stream from byte 136 on (tag at 128); bytes
  // 140..159 overwritten make it undecodable while every tag stays intact.
  const testing::TempDir dir;
  std::ostringstream bytes;
  bytes << std::ifstream(data_dir / "octave_sys_v7.mat", std::ios::binary).rdbuf();
  std::string damaged = bytes.str();
  damaged.replace(140, 20, std::string(20, '\xff'));
  const auto file = dir.write("bad.mat", damaged);
  EXPECT_THAT([&] { read_matrices(file); },
              ThrowsMessage<FileError>(AllOf(HasSubstr(file.string()), HasSubstr("variable 1"))));
}

TEST(MatFiles, ReadsV73Hdf5) {
  // A v7.3 (HDF5) file written by matio itself: read_matrices goes through the same matio.
  const testing::TempDir dir;
  const auto file = dir / "v73.mat";
  const Matrix M = matrix(2, 3, {1, 2, 3, 4, 5, 0.1});
  std::size_t dims[2] = {2, 3};
  mat_t* mat = Mat_CreateVer(file.c_str(), nullptr, MAT_FT_MAT73);
  ASSERT_NE(mat, nullptr);
  matvar_t* variable = Mat_VarCreate("M", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                     const_cast<double*>(M.data()), MAT_F_DONT_COPY_DATA);
  ASSERT_EQ(Mat_VarWrite(mat, variable, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(variable);
  Mat_Close(mat);
  EXPECT_TRUE(same_bits(read_matrices(file).at("M").value, M));
}

// Oracle (the documented limit, by arithmetic): an empty 100000 × 100000 sparse variable is a
// file of a few hundred bytes (zlib) whose dense form would be 80 GB; it is refused from its
// header, naming the variable, its size and the limit, before anything is allocated.
TEST(MatFiles, VariableBeyondTheSizeLimitIsRefusedBeforeReading) {
  const testing::TempDir dir;
  const auto file = dir / "huge.mat";
  constexpr std::size_t n = 100000;  // n² = 1e10 > kMaxMatEntries = 2^27
  std::vector<mat_uint32_t> jc(n + 1, 0);
  std::vector<mat_uint32_t> ir(1, 0);
  std::vector<double> values(1, 0.0);
  mat_sparse_t sparse{};
  sparse.nzmax = 1;
  sparse.ir = ir.data();
  sparse.nir = 1;
  sparse.jc = jc.data();
  sparse.njc = n + 1;
  sparse.ndata = 0;
  sparse.data = values.data();
  std::size_t dims[2] = {n, n};
  mat_t* mat = Mat_CreateVer(file.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  matvar_t* variable =
      Mat_VarCreate("K", MAT_C_SPARSE, MAT_T_DOUBLE, 2, dims, &sparse, MAT_F_DONT_COPY_DATA);
  ASSERT_EQ(Mat_VarWrite(mat, variable, MAT_COMPRESSION_ZLIB), 0);
  Mat_VarFree(variable);
  Mat_Close(mat);
  EXPECT_LT(fs::file_size(file), 4096u);
  EXPECT_THAT([&] { read_matrices(file); },
              ThrowsMessage<FileError>(AllOf(HasSubstr(file.string()),
                                             HasSubstr("variable 'K' is 100000×100000"),
                                             HasSubstr("limit of 134217728 entries"))));
}

// Oracle (MAT-File Format, "Data Element Format": a sub-element lies inside its array): a struct
// whose char field's data tag claims 0x70000000 bytes in a variable of a few hundred is refused,
// naming the file and the variable, before matio allocates the 1.9 GB the tag asks for (the
// fuzz finding fuzz/regressions/mat/struct_field_tag_claims_1.9GB.mat).
TEST(MatFiles, NestedElementBeyondItsArrayIsRefusedBeforeReading) {
  const testing::TempDir dir;
  const auto file = dir / "nested.mat";
  std::size_t one[2] = {1, 1};
  std::size_t six[2] = {1, 6};
  const char* names[] = {"s"};
  char text[] = "abcdef";
  mat_t* mat = Mat_CreateVer(file.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  matvar_t* outer = Mat_VarCreateStruct("meta", 2, one, names, 1);
  Mat_VarSetStructFieldByName(outer, "s", 0,
                              Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, six, text, 0));
  ASSERT_EQ(Mat_VarWrite(mat, outer, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(outer);
  Mat_Close(mat);
  std::ostringstream bytes;
  bytes << std::ifstream(file, std::ios::binary).rdbuf();
  std::string damaged = bytes.str();
  const std::size_t data = damaged.find("abcdef");  // the field's data, after its 8-byte tag
  ASSERT_NE(data, std::string::npos);
  ASSERT_GE(data, 8u);
  damaged.replace(data - 4, 4, std::string("\x00\x00\x00\x70", 4));  // 0x70000000 bytes
  std::ofstream(file, std::ios::binary | std::ios::trunc) << damaged;
  EXPECT_THAT([&] { read_matrices(file); },
              ThrowsMessage<FileError>(AllOf(HasSubstr(file.string()), HasSubstr("variable 1"),
                                             HasSubstr("does not fit in its array"))));
}

}  // namespace
}  // namespace quell
