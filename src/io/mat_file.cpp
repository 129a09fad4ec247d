// MATLAB MAT files through matio (https://github.com/tbeu/matio, Debian libmatio 1.5.23, built
// with zlib and HDF5: it reads v4, v5/v6, v7 (compressed v5) and v7.3 (HDF5) files). The layout
// of variables follows MathWorks, "MAT-File Format" (R2024a), chapter 1: column-major data,
// numeric classes, logical as uint8 with a flag, char arrays, cells, sparse in CSC form.
#include <fmt/format.h>
#include <matio.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "file_content.hpp"
#include "quell/base/error.hpp"
#include "quell/base/text.hpp"

namespace quell::io {
namespace {

namespace fs = std::filesystem;

struct CloseMat {
  void operator()(mat_t* file) const { Mat_Close(file); }
};
struct FreeVariable {
  void operator()(matvar_t* variable) const { Mat_VarFree(variable); }
};
using MatFile = std::unique_ptr<mat_t, CloseMat>;
using MatVariable = std::unique_ptr<matvar_t, FreeVariable>;

template <class T>
double element_as(const void* data, std::size_t k) {
  return static_cast<double>(static_cast<const T*>(data)[k]);
}

// Entry k of a numeric data block of the given matio type, as double; nullopt for a type that
// is not a real number.
std::optional<double> element(const void* data, matio_types type, std::size_t k) {
  switch (type) {
    case MAT_T_DOUBLE:
      return element_as<double>(data, k);
    case MAT_T_SINGLE:
      return element_as<float>(data, k);
    case MAT_T_INT8:
      return element_as<mat_int8_t>(data, k);
    case MAT_T_UINT8:
      return element_as<mat_uint8_t>(data, k);
    case MAT_T_INT16:
      return element_as<mat_int16_t>(data, k);
    case MAT_T_UINT16:
      return element_as<mat_uint16_t>(data, k);
    case MAT_T_INT32:
      return element_as<mat_int32_t>(data, k);
    case MAT_T_UINT32:
      return element_as<mat_uint32_t>(data, k);
    case MAT_T_INT64:
      return element_as<mat_int64_t>(data, k);
    case MAT_T_UINT64:
      return element_as<mat_uint64_t>(data, k);
    default:
      return std::nullopt;
  }
}

bool is_numeric_class(matio_classes type) { return type >= MAT_C_DOUBLE && type <= MAT_C_UINT64; }

Eigen::Index rows_of(const matvar_t& v) { return static_cast<Eigen::Index>(v.dims[0]); }
Eigen::Index cols_of(const matvar_t& v) { return static_cast<Eigen::Index>(v.dims[1]); }

std::optional<Matrix> dense_matrix(const matvar_t& v) {
  Matrix M(rows_of(v), cols_of(v));
  if (M.size() > 0 && v.data == nullptr) return std::nullopt;
  if (v.data_type == MAT_T_DOUBLE) {  // both column-major: one copy (a long time series)
    std::copy_n(static_cast<const double*>(v.data), M.size(), M.data());
    return M;
  }
  for (Eigen::Index k = 0; k < M.size(); ++k) {
    const auto value = element(v.data, v.data_type, static_cast<std::size_t>(k));
    if (!value) return std::nullopt;
    M.data()[k] = *value;  // both column-major
  }
  return M;
}

// Sparse (compressed sparse column: jc column starts, ir row indices) made dense; nullopt when a
// column's entries run past the ir or data entries matio read (jc past ndata read beyond `data`:
// AddressSanitizer, fuzz/regressions/mat).
std::optional<Matrix> sparse_matrix(const matvar_t& v) {
  Matrix M = Matrix::Zero(rows_of(v), cols_of(v));
  const auto* sparse = static_cast<const mat_sparse_t*>(v.data);
  if (sparse == nullptr) return M.size() == 0 ? std::optional<Matrix>(M) : std::nullopt;
  if (sparse->njc < static_cast<mat_uint32_t>(M.cols() + 1)) return std::nullopt;
  for (Eigen::Index j = 0; j < M.cols(); ++j)
    for (auto k = sparse->jc[j]; k < sparse->jc[j + 1]; ++k) {
      if (k >= sparse->nir || k >= sparse->ndata) return std::nullopt;
      const auto value = element(sparse->data, v.data_type, k);
      if (!value || sparse->ir[k] >= M.rows()) return std::nullopt;
      M(sparse->ir[k], j) = *value;
    }
  return M;
}

std::optional<Matrix> real_matrix(const matvar_t& v) {
  if (v.rank != 2 || v.isComplex) return std::nullopt;
  if (is_numeric_class(v.class_type)) return dense_matrix(v);
  if (v.class_type == MAT_C_SPARSE) return sparse_matrix(v);
  return std::nullopt;
}

void append_utf8(std::string& text, unsigned code) {
  if (code < 0x80) {
    text += static_cast<char>(code);
  } else if (code < 0x800) {
    text += static_cast<char>(0xC0 | (code >> 6));
    text += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    text += static_cast<char>(0xE0 | (code >> 12));
    text += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    text += static_cast<char>(0x80 | (code & 0x3F));
  }
}

// The rows of a char array (trailing blanks removed, as MATLAB pads char matrices); nullopt for
// a variable that is not a 2-D char array.
std::optional<std::vector<std::string>> char_rows(const matvar_t& v) {
  if (v.class_type != MAT_C_CHAR || v.rank != 2 || (v.data_size != 1 && v.data_size != 2))
    return std::nullopt;
  const Eigen::Index rows = rows_of(v), cols = cols_of(v);
  // A corrupted file's dimensions may promise more characters than matio read (nbytes): the
  // rows are read only when the data holds all of them.
  const std::size_t characters = v.dims[0] * v.dims[1];
  if ((characters > 0 && v.data == nullptr) ||
      (v.dims[1] != 0 && characters / v.dims[1] != v.dims[0]) ||
      characters > v.nbytes / static_cast<std::size_t>(v.data_size))
    return std::nullopt;
  std::vector<std::string> lines(static_cast<std::size_t>(rows));
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      const auto k = static_cast<std::size_t>(i + j * rows);
      if (v.data_size == 1)
        lines[static_cast<std::size_t>(i)] += static_cast<const char*>(v.data)[k];
      else
        append_utf8(lines[static_cast<std::size_t>(i)],
                    static_cast<const mat_uint16_t*>(v.data)[k]);
    }
    auto& line = lines[static_cast<std::size_t>(i)];
    line.erase(line.find_last_not_of(' ') + 1);
  }
  return lines;
}

// A char row, or a cell array whose every element is a char row.
std::optional<std::vector<std::string>> string_list(matvar_t& v) {
  if (v.class_type == MAT_C_CHAR) return char_rows(v);
  if (v.class_type != MAT_C_CELL || v.rank != 2) return std::nullopt;
  std::vector<std::string> list;
  const std::size_t count = v.dims[0] * v.dims[1];
  for (std::size_t k = 0; k < count; ++k) {
    const matvar_t* cell = Mat_VarGetCell(&v, static_cast<int>(k));
    if (cell == nullptr) return std::nullopt;
    const auto rows = char_rows(*cell);
    if (!rows || rows->size() != 1) return std::nullopt;
    list.push_back(rows->front());
  }
  return list;
}

std::uint32_t uint32_of(const unsigned char* bytes, bool swapped) {
  const std::uint32_t little =
      bytes[0] | (bytes[1] << 8) | (bytes[2] << 16) | (static_cast<std::uint32_t>(bytes[3]) << 24);
  const std::uint32_t big =
      bytes[3] | (bytes[2] << 8) | (bytes[1] << 16) | (static_cast<std::uint32_t>(bytes[0]) << 24);
  return swapped ? big : little;
}

constexpr std::uint32_t kMiMatrix = 14;  // the data type of an array element (MAT-File Format)

constexpr std::uint32_t kMiCompressed = 15;
// The byte counts matio allocates from a compressed variable's first tags, before it inflates
// the rest: its dimensions (4 bytes each) and its name. quell reads 2-D arrays; 32 dimensions and
// 4096 bytes of name are far beyond any file MATLAB or Octave writes.
constexpr std::uint32_t kMaxDimsBytes = 32 * 4;
constexpr std::uint32_t kMaxNameBytes = 4096;

// The first bytes of a zlib stream inflated: up to `size`, fewer when the stream ends or is bad.
std::vector<unsigned char> inflated_prefix(std::vector<unsigned char> compressed,
                                           std::size_t size) {
  std::vector<unsigned char> out(size);
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return {};
  z.next_in = compressed.data();
  z.avail_in = static_cast<uInt>(compressed.size());
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(size);
  inflate(&z, Z_SYNC_FLUSH);
  out.resize(size - z.avail_out);
  inflateEnd(&z);
  return out;
}

// True unless the inflated head of a compressed array (its miMATRIX tag, array flags, dimensions
// and name tags) claims more dimension or name bytes than kMaxDimsBytes, kMaxNameBytes, or a
// small element of more than 4 bytes: matio calloc'ed 2.5 GB for the dimensions of a variable
// of 39 bytes (fuzz/regressions/mat).
bool compressed_head_within_limits(const std::vector<unsigned char>& head, bool swapped) {
  // The byte count of the element at `offset` (a small element's from its first word).
  const auto element_bytes = [&](std::size_t offset) {
    const std::uint32_t word = uint32_of(head.data() + offset, swapped);
    return (word >> 16) != 0 ? std::pair{word >> 16, true}
                             : std::pair{uint32_of(head.data() + offset + 4, swapped), false};
  };
  constexpr std::size_t kDims = 8 + 16;      // after the miMATRIX tag and the array flags element
  if (head.size() < kDims + 8) return true;  // matio finds what is wrong with it
  const auto [dims, dims_small] = element_bytes(kDims);
  if (dims > (dims_small ? 4 : kMaxDimsBytes)) return false;
  const std::size_t name = dims_small ? kDims + 8 : kDims + 8 + (dims + 7) / 8 * 8;
  if (head.size() < name + 8) return true;
  const auto [name_bytes, name_small] = element_bytes(name);
  return name_bytes <= (name_small ? 4 : kMaxNameBytes);
}

// True when the inflated head of a compressed array is of a class that matio allocates from
// the array's dimensions (char and the numeric classes, MAT-File Format "Array Flags": mxCHAR 4,
// mxDOUBLE 6 … mxUINT64 15), which require_variable_sizes bounds by kMaxMatEntries before any
// data is read: its nested tags need no walk, which would inflate the whole variable a second
// time (zlib is ~20 % of `quell reduce`'s CPU on an 800-state model). Cells, structs, objects
// and sparse arrays allocate what their nested tags claim, and are walked.
bool allocated_from_dimensions(const std::vector<unsigned char>& head, bool swapped) {
  if (head.size() < 8 + 8 + 4) return false;
  const std::uint32_t array_class = uint32_of(head.data() + 16, swapped) & 0xFFu;
  return array_class == 4 || (array_class >= 6 && array_class <= 15);
}

// A zlib stream inflated forward, for walking its data elements without holding them.
class InflatedStream {
 public:
  explicit InflatedStream(std::vector<unsigned char> compressed)
      : compressed_(std::move(compressed)) {
    initialized_ = inflateInit(&z_) == Z_OK;
    ok_ = initialized_;
    z_.next_in = compressed_.data();
    z_.avail_in = static_cast<uInt>(compressed_.size());
  }
  InflatedStream(const InflatedStream&) = delete;
  InflatedStream& operator=(const InflatedStream&) = delete;
  ~InflatedStream() {
    if (initialized_) inflateEnd(&z_);
  }

  // Inflates up to `position` (≥ the bytes inflated so far) and `size` more bytes into `out`;
  // false when the stream ends (or is corrupt) first.
  bool read_at(std::uint64_t position, unsigned char* out, std::size_t size) {
    std::array<unsigned char, 4096> discard{};
    while (ok_ && inflated_ < position)
      if (!inflate_into(discard.data(), static_cast<std::size_t>(std::min<std::uint64_t>(
                                            discard.size(), position - inflated_))))
        return false;
    for (std::size_t done = 0; ok_ && done < size;) {
      const std::uint64_t before = inflated_;
      if (!inflate_into(out + done, size - done)) return false;
      done += static_cast<std::size_t>(inflated_ - before);
    }
    return ok_;
  }

 private:
  bool inflate_into(unsigned char* out, std::size_t size) {
    z_.next_out = out;
    z_.avail_out = static_cast<uInt>(size);
    const int status = inflate(&z_, Z_NO_FLUSH);
    const std::size_t produced = size - z_.avail_out;
    inflated_ += produced;
    if (produced == 0 || (status != Z_OK && status != Z_STREAM_END)) ok_ = produced > 0;
    return produced > 0;
  }

  std::vector<unsigned char> compressed_;
  z_stream z_{};
  bool initialized_ = false;
  bool ok_ = false;  // more bytes may follow
  std::uint64_t inflated_ = 0;
};

// A variable's bytes held in memory, read as InflatedStream reads a compressed one.
class ByteSpan {
 public:
  explicit ByteSpan(const std::vector<unsigned char>& bytes) : bytes_(bytes) {}
  bool read_at(std::uint64_t position, unsigned char* out, std::size_t size) const {
    if (position > bytes_.size() || size > bytes_.size() - position) return false;
    std::copy_n(bytes_.begin() + static_cast<std::ptrdiff_t>(position), size, out);
    return true;
  }

 private:
  const std::vector<unsigned char>& bytes_;
};

// The offset of the first element of a variable (its miMATRIX element from the tag on, in memory
// or as an inflated stream) that does not fit in its array or whose data the source does not
// hold; nullopt if none. The walk visits the array's sub-elements and those of its nested arrays
// in turn, in source order (a stack of the arrays' ends, not recursion: the depth is the file's
// to choose). A tag's first word carries the byte count of a small element in its upper 16 bits
// (at most 4 bytes, in the tag's 8); another element has an 8-byte tag, its byte count in the
// second word, then its data padded to 8 bytes. matio allocates what a nested tag claims before
// it reads (a struct field's tag claimed 1.9 GB in a plain variable, 5 GB deep in a compressed
// one: fuzz/regressions/mat), so every count must fit in its parent.
template <class Source>
std::optional<std::uint64_t> element_beyond_parent(Source& source, bool swapped) {
  std::vector<std::uint64_t> ends;  // of the arrays that hold `position`, innermost last
  std::array<unsigned char, 8> tag{};
  for (std::uint64_t position = 0;;) {
    while (!ends.empty() && position >= ends.back()) ends.pop_back();
    if (ends.empty() && position > 0) return std::nullopt;  // past the variable's one array
    if (!source.read_at(position, tag.data(), 8))
      return ends.empty() ? std::nullopt : std::optional(position);
    const std::uint32_t word = uint32_of(tag.data(), swapped);
    const bool small = (word >> 16) != 0;
    const std::uint64_t count = small ? word >> 16 : uint32_of(tag.data() + 4, swapped);
    const std::uint64_t end = position + 8 + (small ? 0 : count);
    if ((small && count > 4) || (!ends.empty() && end > ends.back())) return position;
    if (!small && word == kMiMatrix) {
      ends.push_back(end);
      position += 8;
      continue;
    }
    if (!small && count > 0 && !source.read_at(end - 1, tag.data(), 1)) return position;
    const std::uint64_t next = small ? end : position + 8 + (count + 7) / 8 * 8;
    position = ends.empty() ? next : std::min(ends.back(), next);
  }
}

// The number of top-level data elements (variables) of a v5 file, found by walking their tags:
// a 128-byte header ending in the endian indicator "IM" (or "MI" if the writer's byte order was
// the other one), then elements of an 8-byte tag (type, byte count) and their data (MAT-File
// Format, "Data Element Format"). matio stops silently at a cut variable; this walk does not.
// The elements nested in a variable must each fit in their parent (element_beyond_parent, on
// the bytes or on the inflated stream of a compressed one, miCOMPRESSED).
std::size_t count_v5_elements(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> header(128);
  in.read(reinterpret_cast<char*>(header.data()), 128);
  const bool swapped = header[126] == 'M';
  const auto size = static_cast<std::uintmax_t>(fs::file_size(path));
  std::size_t count = 0;
  for (std::uintmax_t offset = 128; offset < size; ++count) {
    std::array<unsigned char, 8> tag{};
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(reinterpret_cast<char*>(tag.data()), 8);
    const std::uint32_t bytes = uint32_of(tag.data() + 4, swapped);
    const std::uintmax_t end = offset + 8 + bytes;
    require<FileError>(in.gcount() == 8 && end <= size,
                       "{}: truncated MAT file: variable {} needs bytes up to {}, the file has {}",
                       display(path), count + 1, end, size);
    if (uint32_of(tag.data(), swapped) == kMiCompressed) {
      std::vector<unsigned char> compressed(bytes);
      in.read(reinterpret_cast<char*>(compressed.data()), static_cast<std::streamsize>(bytes));
      const std::vector<unsigned char> head =
          inflated_prefix(compressed, 8 + 16 + 8 + kMaxDimsBytes + 8);
      require<FileError>(
          compressed_head_within_limits(head, swapped),
          "{}: variable {} claims more than {} dimensions or a name of more than {} bytes",
          display(path), count + 1, kMaxDimsBytes / 4, kMaxNameBytes);
      InflatedStream stream(std::move(compressed));
      const std::optional<std::uint64_t> beyond = allocated_from_dimensions(head, swapped)
                                                      ? std::nullopt
                                                      : element_beyond_parent(stream, swapped);
      require<FileError>(!beyond,
                         "{}: corrupt MAT file: variable {} has an element at inflated byte {} "
                         "that does not fit in its array or is cut short",
                         display(path), count + 1, beyond.value_or(0));
    }
    if (uint32_of(tag.data(), swapped) == kMiMatrix) {
      std::vector<unsigned char> element(tag.begin(), tag.end());
      element.resize(8 + std::size_t(bytes));
      in.read(reinterpret_cast<char*>(element.data() + 8), static_cast<std::streamsize>(bytes));
      const ByteSpan span(element);
      const std::optional<std::uint64_t> beyond = element_beyond_parent(span, swapped);
      require<FileError>(!beyond,
                         "{}: corrupt MAT file: variable {} has an element at byte {} "
                         "that does not fit in its array or is cut short",
                         display(path), count + 1, offset + beyond.value_or(0));
    }
    offset = end;
  }
  return count;
}

// The dimensions of a variable as "R×C×...".
std::string dims_text(const matvar_t& v) {
  std::string text;
  for (int k = 0; k < v.rank; ++k) text += fmt::format("{}{}", k > 0 ? "×" : "", v.dims[k]);
  return text;
}

// Every variable's size from its header (Mat_VarReadNextInfo reads no data) against
// kMaxMatEntries, then back to the first variable.
void require_variable_sizes(mat_t* file, const fs::path& path) {
  for (;;) {
    const MatVariable info(Mat_VarReadNextInfo(file));
    if (info == nullptr) break;
    std::size_t entries = 1;
    bool within = true;
    for (int k = 0; k < info->rank && within; ++k) {
      const std::size_t d = info->dims[k];
      within = d == 0 || entries <= kMaxMatEntries / d;
      entries = within ? entries * d : entries;
    }
    require<FileError>(within && entries <= kMaxMatEntries,
                       "{}: variable '{}' is {}, more than the limit of {} entries", display(path),
                       info->name == nullptr ? "" : info->name, dims_text(*info), kMaxMatEntries);
  }
  require<FileError>(Mat_Rewind(file) == 0, "{}: cannot rewind the MAT file", display(path));
}

MatFile open_mat_for_reading(const fs::path& path) {
  open_for_reading(path);
  MatFile file(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  require<FileError>(file != nullptr, "{}: not a MAT file (matio cannot read its header)",
                     display(path));
  return file;
}

std::array<std::size_t, 2> dims_of(Eigen::Index rows, Eigen::Index cols) {
  return {static_cast<std::size_t>(rows), static_cast<std::size_t>(cols)};
}

// matio does not write through the data pointer; MAT_F_DONT_COPY_DATA keeps it borrowed.
MatVariable double_array(const std::string& name, const Matrix& M) {
  auto dims = dims_of(M.rows(), M.cols());
  return MatVariable(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims.data(),
                                   const_cast<double*>(M.data()), MAT_F_DONT_COPY_DATA));
}

// A 1×k cell array of char rows (UTF-8, as MATLAB reads them from a v7 file).
MatVariable char_cell(const std::string& name, const std::vector<std::string>& list) {
  auto dims = dims_of(1, std::ssize(list));
  MatVariable cell(Mat_VarCreate(name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims.data(), nullptr, 0));
  for (std::size_t k = 0; cell != nullptr && k < list.size(); ++k) {
    auto text_dims = dims_of(1, std::ssize(list[k]));
    matvar_t* text = Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, text_dims.data(),
                                   const_cast<char*>(list[k].data()), 0);
    if (text == nullptr) return nullptr;
    Mat_VarSetCell(cell.get(), static_cast<int>(k), text);  // the cell owns it now
  }
  return cell;
}

// A 1×1 struct of the numeric fields of `fields` (each written as a 1×k double row).
MatVariable numeric_struct(const std::string& name, const MatrixSet& fields) {
  std::vector<const char*> names;
  for (const auto& entry : fields) names.push_back(entry.first.c_str());
  auto dims = dims_of(1, 1);
  MatVariable variable(Mat_VarCreateStruct(name.c_str(), 2, dims.data(), names.data(),
                                           static_cast<unsigned>(names.size())));
  for (const auto& [field, entry] : fields) {
    if (variable == nullptr) break;
    auto row_dims = dims_of(1, entry.value.size());
    matvar_t* value = Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, row_dims.data(),
                                    const_cast<double*>(entry.value.data()), 0);  // copied
    if (value == nullptr) return nullptr;
    Mat_VarSetStructFieldByName(variable.get(), field.c_str(), 0, value);  // the struct owns it
  }
  return variable;
}

// The numeric fields of a 1×1 struct; nullopt for anything else.
std::optional<MatrixSet> struct_fields(matvar_t& v) {
  if (v.class_type != MAT_C_STRUCT || v.rank != 2 || v.dims[0] * v.dims[1] != 1)
    return std::nullopt;
  MatrixSet fields;
  const unsigned count = Mat_VarGetNumberOfFields(&v);
  char* const* names = Mat_VarGetStructFieldnames(&v);
  for (unsigned k = 0; k < count && names != nullptr; ++k) {
    const matvar_t* field = Mat_VarGetStructFieldByIndex(&v, k, 0);
    if (field == nullptr) continue;
    if (auto M = real_matrix(*field)) fields[names[k]] = {std::move(*M), false};
  }
  return fields;
}

void write_variable(mat_t* file, const fs::path& path, const MatVariable& variable,
                    MatCompression compression) {
  const matio_compression method =
      compression == MatCompression::zlib ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE;
  require<FileError>(variable != nullptr && Mat_VarWrite(file, variable.get(), method) == 0,
                     "{}: cannot write variable '{}'", display(path),
                     variable == nullptr ? "?" : variable->name);
}

}  // namespace

FileContent read_mat_file(const fs::path& path) {
  const MatFile file = open_mat_for_reading(path);
  const bool v5 = Mat_GetVersion(file.get()) == MAT_FT_MAT5;
  const std::size_t elements = v5 ? count_v5_elements(path) : 0;
  require_variable_sizes(file.get(), path);
  FileContent content;
  for (std::size_t count = 0;; ++count) {
    MatVariable variable(Mat_VarReadNext(file.get()));
    require<FileError>(variable != nullptr || !v5 || count == elements,
                       "{}: cannot read variable {} of {} (corrupt MAT file)", display(path),
                       count + 1, elements);
    if (variable == nullptr) break;
    const std::string name = variable->name == nullptr ? "" : variable->name;
    if (auto M = real_matrix(*variable))
      content.matrices[name] = {std::move(*M), false};
    else if (auto list = string_list(*variable))
      content.strings[name] = std::move(*list);
    else if (auto fields = struct_fields(*variable))
      content.structs[name] = std::move(*fields);
  }
  return content;
}

void write_mat_file(const fs::path& path, const std::map<std::string, Matrix>& matrices,
                    const StringLists& strings, const StructSet& structs,
                    MatCompression compression) {
  MatFile file(Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5));
  require<FileError>(file != nullptr, "{}: cannot create a MAT file", display(path));
  for (const auto& [name, M] : matrices)
    write_variable(file.get(), path, double_array(name, M), compression);
  for (const auto& [name, list] : strings)
    write_variable(file.get(), path, char_cell(name, list), compression);
  for (const auto& [name, fields] : structs)
    write_variable(file.get(), path, numeric_struct(name, fields), compression);
  require<FileError>(Mat_Close(file.release()) == 0, "{}: write error on closing", display(path));
  // matio does not report a failed write (a full disk leaves a cut file and Mat_Close still
  // succeeds): walk the written elements, which must be every variable, each complete.
  const std::size_t variables = matrices.size() + strings.size() + structs.size();
  std::size_t written = 0;
  try {
    written = count_v5_elements(path);
  } catch (const FileError& e) {
    throw FileError(fmt::format("{}: write error: the file was cut short (disk full?): {}",
                                display(path), e.what()));
  }
  require<FileError>(written == variables,
                     "{}: write error: the file holds {} of the {} variables (disk full?)",
                     display(path), written, variables);
}

}  // namespace quell::io
