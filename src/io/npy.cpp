// NumPy .npy files, as numpy.lib.format specifies them (NEP 1, "A Simple File Format for NumPy
// Arrays"): the magic string "\x93NUMPY", the version (major, minor bytes), the header's length
// (2 bytes little-endian in version 1.0, 4 bytes in 2.0 and 3.0), the header — the text of a
// Python dict {'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), } padded with spaces and
// ended by '\n' so that the data starts at a multiple of 64 bytes — then the data, row by row
// (C order) or column by column (Fortran order). quell reads and writes 2-D little-endian
// float64 arrays.
#include "quell/io/npy.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "file_content.hpp"
#include "npy_format.hpp"
#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/base/utf8.hpp"
#include "quell/io/atomic_file.hpp"

namespace quell {
namespace io {
namespace {

namespace fs = std::filesystem;

// The data is copied as it is: '<f8' is the host's double only on a little-endian machine.
static_assert(std::endian::native == std::endian::little, "quell's .npy I/O assumes little-endian");

constexpr std::string_view kMagic = "\x93NUMPY";
// The data starts at a multiple of this (numpy.lib.format.ARRAY_ALIGN).
constexpr std::size_t kAlignment = 64;
// Rows of a C-order file read per chunk before they are scattered into columns.
constexpr Eigen::Index kChunkRows = 8192;

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  if (shape.size() == 1) return fmt::format("({},)", shape[0]);
  return fmt::format("({})", fmt::join(shape, ", "));
}

// A recursive-descent reader of the header dict; every error names the file and what was
// expected where.
class HeaderParser {
 public:
  HeaderParser(const fs::path& path, std::string_view text) : path_(path), text_(text) {}

  NpyLayout parse() {
    expect('{');
    std::optional<std::string> descr;
    std::optional<bool> fortran_order;
    std::optional<std::vector<std::uint64_t>> shape;
    while (!accept('}')) {
      const std::string key = string_literal("a key");
      expect(':');
      if (key == "descr" && !descr) {
        descr = string_literal("the value of 'descr'");
      } else if (key == "fortran_order" && !fortran_order) {
        fortran_order = boolean();
      } else if (key == "shape" && !shape) {
        shape = tuple();
      } else {
        fail(fmt::format(
            "{} key '{}' (expected 'descr', 'fortran_order', 'shape' once each)",
            key == "descr" || key == "fortran_order" || key == "shape" ? "repeated" : "unexpected",
            key));
      }
      if (!accept(',')) {
        expect('}');
        break;
      }
    }
    skip_spaces();
    if (position_ != text_.size()) {
      std::string_view rest = text_.substr(position_);
      rest = rest.substr(0, rest.find_last_not_of(" \n") + 1);
      fail(fmt::format("unexpected text after the dict at offset {}: '{}'", position_, rest));
    }
    for (const auto& [present, name] : {std::pair{descr.has_value(), "descr"},
                                        std::pair{fortran_order.has_value(), "fortran_order"},
                                        std::pair{shape.has_value(), "shape"}})
      if (!present) fail(fmt::format("missing '{}'", name));
    if (*descr != "<f8")
      fail(fmt::format("'descr' is '{}', expected '<f8' (little-endian float64)", *descr));
    if (shape->size() != 2)
      fail(fmt::format("'shape' is {}, expected 2 dimensions (rows, columns)", shape_text(*shape)));
    shape_ = *shape;
    return {static_cast<Eigen::Index>((*shape)[0]), static_cast<Eigen::Index>((*shape)[1]),
            *fortran_order, 0};
  }

  const std::vector<std::uint64_t>& shape() const { return shape_; }

 private:
  // `what` may quote the header's bytes: echoed as valid UTF-8.
  [[noreturn]] void fail(const std::string& what) const {
    throw FileError(fmt::format("{}: .npy header: {}", display(path_), valid_utf8(what)));
  }

  void skip_spaces() {
    while (position_ < text_.size() && (text_[position_] == ' ' || text_[position_] == '\n'))
      ++position_;
  }

  bool accept(char c) {
    skip_spaces();
    if (position_ < text_.size() && text_[position_] == c) {
      ++position_;
      return true;
    }
    return false;
  }

  std::string found() const {
    return position_ < text_.size() ? fmt::format("'{}'", text_[position_]) : "the end";
  }

  void expect(char c) {
    if (!accept(c)) fail(fmt::format("expected '{}' at offset {}, got {}", c, position_, found()));
  }

  std::string string_literal(std::string_view what) {
    skip_spaces();
    const char quote = position_ < text_.size() ? text_[position_] : '\0';
    if (quote != '\'' && quote != '"')
      fail(fmt::format("expected {} (a quoted string) at offset {}, got {}", what, position_,
                       found()));
    const std::size_t close = text_.find(quote, position_ + 1);
    if (close == std::string_view::npos) fail(fmt::format("unterminated string in {}", what));
    std::string value(text_.substr(position_ + 1, close - position_ - 1));
    position_ = close + 1;
    return value;
  }

  bool boolean() {
    skip_spaces();
    for (const auto& [word, value] : {std::pair{"True", true}, std::pair{"False", false}})
      if (text_.substr(position_).starts_with(word)) {
        position_ += std::strlen(word);
        return value;
      }
    fail(fmt::format("'fortran_order' must be True or False, got {}", found()));
  }

  std::vector<std::uint64_t> tuple() {
    expect('(');
    std::vector<std::uint64_t> dims;
    while (!accept(')')) {
      skip_spaces();
      std::uint64_t dim = 0;
      const char* first = text_.data() + position_;
      const auto [end, error] = std::from_chars(first, text_.data() + text_.size(), dim);
      if (error != std::errc())
        fail(fmt::format("'shape' must be a tuple of non-negative integers, got {} at offset {}",
                         found(), position_));
      position_ += static_cast<std::size_t>(end - first);
      dims.push_back(dim);
      if (!accept(',')) {
        expect(')');
        break;
      }
    }
    return dims;
  }

  const fs::path& path_;
  std::string_view text_;
  std::size_t position_ = 0;
  std::vector<std::uint64_t> shape_;
};

std::uint32_t little_endian(const unsigned char* bytes, int count) {
  std::uint32_t value = 0;
  for (int k = count - 1; k >= 0; --k) value = (value << 8) | bytes[k];
  return value;
}

// The header length field's size for a supported version.
int length_bytes(const fs::path& path, unsigned major, unsigned minor) {
  require<FileError>((major == 1 || major == 2 || major == 3) && minor == 0,
                     "{}: .npy version {}.{} is not supported (expected 1.0, 2.0 or 3.0)",
                     display(path), major, minor);
  return major == 1 ? 2 : 4;
}

void require_read(std::ifstream& in, const fs::path& path) {
  require<FileError>(bool(in), "{}: read error", display(path));
}

// The header's text: 'shape' and the order, the data's offset, with the data's size checked
// against the file's before the caller allocates anything.
NpyLayout read_layout(std::ifstream& in, const fs::path& path, std::uintmax_t file_size) {
  std::array<unsigned char, 12> prefix{};
  in.read(reinterpret_cast<char*>(prefix.data()), std::min<std::streamsize>(12, file_size));
  require<FileError>(
      file_size >= 10 &&
          std::string_view(reinterpret_cast<const char*>(prefix.data()), kMagic.size()) == kMagic,
      "{}: not a .npy file (expected it to start with \"\\x93NUMPY\")", display(path));
  in.clear();  // a file shorter than 12 bytes ends the read early
  const int count = length_bytes(path, prefix[6], prefix[7]);
  const std::uint64_t start = 8 + static_cast<std::uint64_t>(count);
  require<FileError>(file_size >= start,
                     "{}: truncated .npy file: {} bytes, the header's length "
                     "alone needs {}",
                     display(path), file_size, start);
  const std::uint64_t offset = start + little_endian(prefix.data() + 8, count);
  require<FileError>(offset <= file_size,
                     "{}: truncated .npy file: the header needs {} bytes, the file has {}",
                     display(path), offset, file_size);
  std::string header(static_cast<std::size_t>(offset - start), '\0');
  in.seekg(static_cast<std::streamoff>(start));
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  require_read(in, path);
  require<FileError>(!header.empty() && header.back() == '\n',
                     "{}: .npy header: expected it to end with a line break", display(path));
  HeaderParser parser(path, header);
  NpyLayout layout = parser.parse();
  layout.data_offset = offset;
  // rows × cols × 8 may overflow 64 bits for a hostile header: checked by division first.
  const std::uint64_t available = file_size - offset;
  const auto rows = parser.shape()[0], cols = parser.shape()[1];
  const bool representable =
      rows == 0 || cols <= std::numeric_limits<std::uint64_t>::max() / 8 / rows;
  const std::string needed =
      representable ? fmt::format("{}", rows * cols * 8) : fmt::format("{}·{}·8", rows, cols);
  require<FileError>(representable && rows * cols * 8 == available,
                     "{}: .npy data: 'shape' {} needs {} bytes, the file holds {} after the header",
                     display(path), shape_text(parser.shape()), needed, available);
  return layout;
}

}  // namespace

NpyReader open_npy(const fs::path& path) {
  open_for_reading(path);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  require<FileError>(!ec, "{}: cannot open ({})", display(path), ec.message());
  NpyReader reader{std::ifstream(path, std::ios::binary), {}};
  reader.layout = read_layout(reader.in, path, size);
  reader.in.seekg(static_cast<std::streamoff>(reader.layout.data_offset));
  return reader;
}

void read_npy_columns(NpyReader& reader, const fs::path& path,
                      const std::vector<double*>& columns) {
  const Eigen::Index rows = reader.layout.rows, cols = reader.layout.cols;
  require(std::ssize(columns) == cols, "{}: {} columns to read, the file has {}", display(path),
          columns.size(), cols);
  if (reader.layout.fortran_order) {
    for (double* column : columns)
      reader.in.read(
          reinterpret_cast<char*>(column),
          static_cast<std::streamsize>(rows * static_cast<Eigen::Index>(sizeof(double))));
    require_read(reader.in, path);
    return;
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor chunk(std::min(kChunkRows, rows), cols);
  for (Eigen::Index k0 = 0; k0 < rows; k0 += kChunkRows) {
    const Eigen::Index count = std::min(kChunkRows, rows - k0);
    reader.in.read(reinterpret_cast<char*>(chunk.data()),
                   static_cast<std::streamsize>(count * cols * Eigen::Index(sizeof(double))));
    require_read(reader.in, path);
    for (Eigen::Index j = 0; j < cols; ++j)
      Eigen::Map<Vector>(columns[static_cast<std::size_t>(j)] + k0, count) =
          chunk.col(j).head(count);
  }
}

void write_npy_columns(const fs::path& path, Eigen::Index rows,
                       const std::vector<Eigen::Map<const Matrix>>& blocks) {
  Eigen::Index cols = 0;
  for (const auto& block : blocks) cols += block.cols();
  std::string header =
      fmt::format("{{'descr': '<f8', 'fortran_order': True, 'shape': ({}, {}), }}", rows, cols);
  const std::size_t prefix = kMagic.size() + 4;  // magic, version 1.0, 2-byte length
  header.append(kAlignment - (prefix + header.size() + 1) % kAlignment, ' ');
  header += '\n';
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  require<FileError>(out.is_open(), "{}: cannot create ({})", display(path),
                     errno != 0 ? std::strerror(errno) : "unknown reason");
  const std::array<char, 4> version{1, 0, static_cast<char>(header.size() & 0xff),
                                    static_cast<char>(header.size() >> 8)};
  out.write(kMagic.data(), static_cast<std::streamsize>(kMagic.size()));
  out.write(version.data(), version.size());
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  for (const auto& block : blocks)
    out.write(reinterpret_cast<const char*>(block.data()),
              static_cast<std::streamsize>(block.size() * Eigen::Index(sizeof(double))));
  out.close();
  require<FileError>(!out.fail(), "{}: write error ({})", display(path), std::strerror(errno));
}

}  // namespace io

Matrix read_npy(const std::filesystem::path& path) {
  io::NpyReader reader = io::open_npy(path);
  Matrix M(reader.layout.rows, reader.layout.cols);
  std::vector<double*> columns;
  for (Eigen::Index j = 0; j < M.cols(); ++j) columns.push_back(M.col(j).data());
  io::read_npy_columns(reader, path, columns);
  return M;
}

void write_npy(const std::filesystem::path& path, const Matrix& M) {
  write_atomically(path, [&](const std::filesystem::path& temporary) {
    io::write_npy_columns(temporary, M.rows(),
                          {Eigen::Map<const Matrix>(M.data(), M.rows(), M.cols())});
  });
}

}  // namespace quell
