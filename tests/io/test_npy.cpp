// read_npy / write_npy. Oracles: the bytes numpy.save writes, typed from the format's
// specification (numpy.lib.format, NEP 1: "\x93NUMPY", version, little-endian header length,
// the dict padded with spaces to a multiple of 64 bytes and ended by '\n'; for a 2×3 float64
// array the header length is 118, 'v' in ASCII); the matrix written, for the round trip (bit
// for bit); the field each bad header must name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "quell/base/error.hpp"
#include "quell/io/npy.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The dict, padded to `total` bytes of preamble and header (a multiple of 64), as numpy writes.
std::string padded_header(std::string dict, std::size_t preamble, std::size_t total = 128) {
  dict.append(total - preamble - dict.size() - 1, ' ');
  return dict + '\n';
}

std::string doubles(std::initializer_list<double> values) {
  std::string bytes;
  for (const double v : values) bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  return bytes;
}

// numpy.save of a float64 array with this dict: version 1.0, 2-byte header length.
std::string npy_v1(const std::string& dict, const std::string& data) {
  const std::string header = padded_header(dict, 10);
  std::string bytes = "\x93NUMPY";
  bytes += '\x01';
  bytes += '\x00';
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  return bytes + header + data;
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ostringstream text;
  text << std::ifstream(path, std::ios::binary).rdbuf();
  return text.str();
}

const Matrix kTwoByThree = (Matrix(2, 3) << 1, 2, 3, 4, 5, 6).finished();

TEST(Npy, ReadsNumpysCOrderFile) {
  const testing::TempDir dir;
  const std::string bytes = npy_v1("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }",
                                   doubles({1, 2, 3, 4, 5, 6}));
  ASSERT_EQ(bytes.substr(0, 10), std::string("\x93NUMPY\x01\x00v\x00", 10));  // numpy's bytes
  EXPECT_EQ(read_npy(dir.write("a.npy", bytes)), kTwoByThree);
}

TEST(Npy, ReadsFortranOrderAndVersion2) {
  const testing::TempDir dir;
  const std::string f_order = npy_v1("{'descr': '<f8', 'fortran_order': True, 'shape': (2, 3), }",
                                     doubles({1, 4, 2, 5, 3, 6}));
  EXPECT_EQ(read_npy(dir.write("f.npy", f_order)), kTwoByThree);
  // Version 2.0: a 4-byte header length, so the preamble is 12 bytes.
  const std::string header =
      padded_header("{\"descr\": \"<f8\", \"shape\": (2, 3), \"fortran_order\": False}", 12);
  std::string v2 = "\x93NUMPY";
  v2 += std::string("\x02\x00", 2);
  v2 += static_cast<char>(header.size());
  v2 += std::string(3, '\0');
  EXPECT_EQ(read_npy(dir.write("v2.npy", v2 + header + doubles({1, 2, 3, 4, 5, 6}))), kTwoByThree);
}

TEST(Npy, WritesNumpysBytesForAFortranArray) {
  const testing::TempDir dir;
  write_npy(dir / "a.npy", kTwoByThree);
  EXPECT_EQ(file_bytes(dir / "a.npy"),
            npy_v1("{'descr': '<f8', 'fortran_order': True, 'shape': (2, 3), }",
                   doubles({1, 4, 2, 5, 3, 6})));
  EXPECT_EQ(dir.entries(), std::set<std::string>{"a.npy"});
}

TEST(Npy, RoundTripIsBitExact) {
  const testing::TempDir dir;
  Matrix M(3, 2);
  M << -0.0, 4.9e-324, 1e300, -1.0 / 7.0, std::numeric_limits<double>::quiet_NaN(), 2.5;
  write_npy(dir / "m.npy", M);
  const Matrix read = read_npy(dir / "m.npy");
  ASSERT_EQ(read.rows(), 3);
  ASSERT_EQ(read.cols(), 2);
  EXPECT_EQ(std::memcmp(read.data(), M.data(), sizeof(double) * 6), 0);
  write_npy(dir / "empty.npy", Matrix(0, 4));
  EXPECT_EQ(read_npy(dir / "empty.npy").cols(), 4);
  // The data starts at a multiple of 64 bytes: the file is 64·k bytes of header, 6 doubles.
  EXPECT_EQ(file_bytes(dir / "m.npy").size() % 64, 6 * sizeof(double));
}

void expect_npy_error(const testing::TempDir& dir, const std::string& bytes,
                      const std::string& message) {
  const auto file = dir.write("bad.npy", bytes);
  EXPECT_THAT([&] { read_npy(file); }, ThrowsMessage<FileError>(HasSubstr(file.string() + message)))
      << bytes;
}

TEST(NpyErrors, EachNamesTheField) {
  const testing::TempDir dir;
  const std::string six = doubles({1, 2, 3, 4, 5, 6});
  const auto dict = [](std::string_view descr, std::string_view order, std::string_view shape) {
    return fmt::format("{{'descr': '{}', 'fortran_order': {}, 'shape': {}, }}", descr, order,
                       shape);
  };
  expect_npy_error(dir, "", ": not a .npy file");
  expect_npy_error(dir, "t,y\n0,1\n", ": not a .npy file");
  std::string v4 = npy_v1(dict("<f8", "False", "(2, 3)"), six);
  v4[6] = 4;
  expect_npy_error(dir, v4, ": .npy version 4.0 is not supported (expected 1.0, 2.0 or 3.0)");
  expect_npy_error(dir, npy_v1(dict("<f8", "False", "(2, 3)"), six).substr(0, 60),
                   ": truncated .npy file: the header needs 128 bytes, the file has 60");
  struct BadDict {
    std::string_view descr, order, shape, message;
  };
  for (const auto& [descr, order, shape, message] : {
           BadDict{"<f4", "False", "(2, 3)",
                   "'descr' is '<f4', expected '<f8' (little-endian float64)"},
           BadDict{">f8", "False", "(2, 3)", "'descr' is '>f8', expected '<f8'"},
           BadDict{"<i8", "False", "(2, 3)", "'descr' is '<i8'"},
           BadDict{"<f8", "False", "(6,)",
                   "'shape' is (6,), expected 2 dimensions (rows, columns)"},
           BadDict{"<f8", "False", "(1, 2, 3)", "'shape' is (1, 2, 3), expected 2 dimensions"},
           BadDict{"<f8", "false", "(2, 3)", "'fortran_order' must be True or False, got 'f'"},
           BadDict{"<f8", "False", "(2, -3)",
                   "'shape' must be a tuple of non-negative integers, got '-'"},
       })
    expect_npy_error(dir, npy_v1(dict(descr, order, shape), six),
                     fmt::format(": .npy header: {}", message));
  expect_npy_error(dir, npy_v1("{'descr': '<f8', 'shape': (2, 3)}", six),
                   ": .npy header: missing 'fortran_order'");
  expect_npy_error(
      dir, npy_v1("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), 'x': 1}", six),
      ": .npy header: unexpected key 'x' (expected 'descr', 'fortran_order', 'shape' once each)");
  expect_npy_error(
      dir, npy_v1("{'descr': '<f8', 'descr': '<f8', 'fortran_order': False, 'shape': (2, 3)}", six),
      ": .npy header: repeated key 'descr'");
  expect_npy_error(dir, npy_v1("['descr', '<f8']", six), ": .npy header: expected '{' at offset 0");
  expect_npy_error(dir, npy_v1(dict("<f8", "False", "(2, 3)") + " x", six),
                   ": .npy header: unexpected text after the dict at offset 60: 'x'");
  std::string no_line_end = npy_v1(dict("<f8", "False", "(2, 3)"), six);
  no_line_end[127] = ' ';
  expect_npy_error(dir, no_line_end, ": .npy header: expected it to end with a line break");
}

TEST(NpyErrors, DataSizeIsCheckedBeforeAllocating) {
  const testing::TempDir dir;
  const std::string head = "{'descr': '<f8', 'fortran_order': False, 'shape': ";
  expect_npy_error(
      dir, npy_v1(head + "(2, 3), }", doubles({1, 2, 3, 4, 5})),
      ": .npy data: 'shape' (2, 3) needs 48 bytes, the file holds 40 after the header");
  expect_npy_error(dir, npy_v1(head + "(2, 3), }", doubles({1, 2, 3, 4, 5, 6, 7})),
                   ": .npy data: 'shape' (2, 3) needs 48 bytes, the file holds 56");
  // 2⁴⁰ × 2⁴⁰ doubles: the product overflows 64 bits; refused without an allocation attempt.
  expect_npy_error(dir, npy_v1(head + "(1099511627776, 1099511627776), }", doubles({1})),
                   ": .npy data: 'shape' (1099511627776, 1099511627776) needs "
                   "1099511627776·1099511627776·8 bytes, the file holds 8 after the header");
  expect_npy_error(dir, npy_v1(head + "(100000000000, 4), }", doubles({1})),
                   ": .npy data: 'shape' (100000000000, 4) needs 3200000000000 bytes");
}

TEST(NpyErrors, MissingFile) {
  const testing::TempDir dir;
  EXPECT_THAT([&] { read_npy(dir / "none.npy"); },
              ThrowsMessage<FileError>(HasSubstr("none.npy: cannot open (No such file")));
}

}  // namespace
}  // namespace quell
