// Time series in CSV files (RFC 4180 without quoting): a header row `t,name1,...`, one row per
// sample. Numbers are parsed with fast_float (Lemire, "Number Parsing at a Gigabyte per
// Second", Softw. Pract. Exper. 51, 2021; the algorithm of libstdc++'s std::from_chars, without
// its wrapper: ~25 against ~30 ns a number here) in one pass over the memory-mapped file,
// straight into the columns, and printed in their shortest form (the fewest digits that read back
// to the same double: 0.1 prints as "0.1", not printf's %.17g "0.10000000000000001"), the text of
// std::to_chars by Dragonbox (shortest_double.hpp: ~25 against ~29 ns a number), into buffers
// written piece by piece. Both are independent of the C locale. Long series are read by two
// threads, each counting, then parsing, its half of the rows; and printed by two threads, each
// formatting every other chunk of rows and writing it at its place in the file while the other
// formats the next (text_file.hpp). A row that does not parse is parsed again field by field,
// with std::from_chars, to name the field and what is wrong with it.
#include "quell/io/csv.hpp"

#include <fast_float/fast_float.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "file_content.hpp"
#include "mapped_file.hpp"
#include "quell/base/error.hpp"
#include "quell/base/run_tasks.hpp"
#include "quell/base/text.hpp"
#include "quell/base/utf8.hpp"
#include "quell/io/atomic_file.hpp"
#include "shortest_double.hpp"
#include "text_file.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;

using text::split;
using text::trimmed;

// Rows formatted per write: 4 columns of them fill ~0.5 MB, which stays in the cache.
constexpr Eigen::Index kChunkRows = 8192;
// Rows below which a second thread does not pay for its start (~0.1 ms, ~2000 rows of 4 numbers).
constexpr Eigen::Index kParallelRows = 1 << 16;

// Bytes of text below which a second reader does not pay (~2¹⁶ rows of four numbers).
constexpr std::ptrdiff_t kParallelBytes = std::ptrdiff_t{1} << 22;

// Threads for `rows` rows (`bytes` of text): two for long series on a machine with two cores or
// more.
int threads_for(Eigen::Index rows) {
  return rows >= kParallelRows && std::thread::hardware_concurrency() > 1 ? 2 : 1;
}
int threads_for_bytes(std::ptrdiff_t bytes) {
  return bytes >= kParallelBytes && std::thread::hardware_concurrency() > 1 ? 2 : 1;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

const char* skip_blanks(const char* p, const char* end) {
  while (p != end && is_blank(*p)) ++p;
  return p;
}

// The number in `field` (spaces around it and one leading '+' allowed), or nullopt when it is
// not one.
std::optional<double> number(std::string_view field) {
  std::string_view text = trimmed(field);
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

// The error of a data row the fast parse rejected: the field count, else the first field that
// is not a finite number.
[[noreturn]] void throw_row_error(const fs::path& path, std::size_t line, std::string_view row,
                                  const std::vector<std::string>& names) {
  const auto fields = split(row, ',');
  require<FileError>(fields.size() == names.size(), "{}:{}: expected {} fields, got {}",
                     io::display(path), line, names.size(), fields.size());
  for (std::size_t j = 0; j < fields.size(); ++j) {
    const auto value = number(fields[j]);
    // The names and the field are the file's bytes: echoed as valid UTF-8.
    require<FileError>(value.has_value(), "{}:{}: column '{}': '{}' is not a number",
                       io::display(path), line, valid_utf8(names[j]),
                       valid_utf8(trimmed(fields[j])));
    require<FileError>(std::isfinite(*value), "{}:{}: column '{}': '{}' is not a finite number",
                       io::display(path), line, valid_utf8(names[j]),
                       valid_utf8(trimmed(fields[j])));
  }
  throw FileError(fmt::format("{}:{}: cannot parse the row", io::display(path), line));
}

std::vector<std::string> header_names(const fs::path& path, std::string_view header,
                                      std::string_view first_column) {
  std::vector<std::string> names;
  for (const auto field : split(header, ',')) names.emplace_back(trimmed(field));
  require<FileError>(names[0] == first_column, "{}:1: first column must be '{}', got '{}'",
                     io::display(path), first_column, valid_utf8(names[0]));
  for (std::size_t j = 1; j < names.size(); ++j)
    require<FileError>(!names[j].empty(), "{}:1: column {} has an empty name", io::display(path),
                       j + 1);
  return names;
}

// Parses the text [begin, end), rows first … last − 1 of the data (the text holds exactly those
// rows, the last one without its line break), into the columns: t, then values. Returns false at
// the first row that is not `columns` finite numbers separated by commas, with `row_begin` at
// that row.
bool parse_rows(const char* begin, const char* end, Eigen::Index first, Eigen::Index last,
                Vector& t, Matrix& values, const char*& row_begin) {
  const Eigen::Index columns = values.cols() + 1;
  const char* p = begin;
  for (Eigen::Index k = first; k < last; ++k) {
    row_begin = p;
    for (Eigen::Index j = 0; j < columns; ++j) {
      p = skip_blanks(p, end);
      if (p != end && *p == '+') ++p;
      double value = 0.0;
      const auto [after, error] = fast_float::from_chars(p, end, value);
      if (error != std::errc() || !std::isfinite(value)) return false;
      p = skip_blanks(after, end);
      const char separator = j + 1 < columns ? ',' : '\n';
      if (p != end && *p != separator) return false;
      if (p == end && j + 1 < columns) return false;
      (j == 0 ? t(k) : values(k, j - 1)) = value;
      if (p != end) ++p;
    }
  }
  return true;
}

// The text of the rows split at line breaks into parts of about equal size, one per thread, and
// the rows of each, counted by the threads together.
class RowParts {
 public:
  RowParts(const char* data, const char* end, int threads) : begin_{data}, end_(end) {
    for (int p = 1; p < threads; ++p) {
      // The part starts after the first line break at or past its share of the bytes.
      const char* guess = data + (end - data) * p / threads;
      const char* split = std::find(std::max(guess, begin_.back()), end, '\n');
      if (split == end) break;
      begin_.push_back(split + 1);
    }
    std::vector<Eigen::Index> rows(begin_.size());
    run_tasks(int(parts()), [&](int p) {
      rows[std::size_t(p)] = Eigen::Index(text::count_line_breaks(text(std::size_t(p)))) + 1;
    });
    first_.push_back(0);
    for (const Eigen::Index count : rows) first_.push_back(first_.back() + count);
  }

  std::size_t parts() const { return begin_.size(); }
  Eigen::Index samples() const { return first_.back(); }
  Eigen::Index first_row(std::size_t p) const { return first_[p]; }
  // Part p's rows, the last one without its line break.
  std::string_view text(std::size_t p) const {
    const char* part_end = p + 1 < begin_.size() ? begin_[p + 1] - 1 : end_;
    return {begin_[p], static_cast<std::size_t>(part_end - begin_[p])};
  }

 private:
  std::vector<const char*> begin_;
  const char* end_;
  std::vector<Eigen::Index> first_;  // the first row of each part, then the number of rows
};

// The rows of `parts` parsed by one thread a part into t and values. Returns nullptr, or the start
// of the first row that does not parse.
const char* parse_data(const RowParts& parts, Vector& t, Matrix& values) {
  std::vector<const char*> failed(parts.parts(), nullptr);
  run_tasks(int(parts.parts()), [&](int p) {
    const auto i = std::size_t(p);
    const std::string_view text = parts.text(i);
    const char* row = nullptr;
    if (!parse_rows(text.data(), text.data() + text.size(), parts.first_row(i),
                    parts.first_row(i + 1), t, values, row))
      failed[i] = row;
  });
  for (const char* row : failed)
    if (row) return row;
  return nullptr;
}

// Formats rows [first, last) of the blocks side by side into `out`, which has room for them at
// `row_chars` characters a row; returns the end of the text.
char* format_rows(const std::vector<Eigen::Map<const Matrix>>& blocks, Eigen::Index first,
                  Eigen::Index last, char* out) {
  for (Eigen::Index k = first; k < last; ++k) {
    const char* const row = out;
    for (const auto& block : blocks)
      for (Eigen::Index j = 0; j < block.cols(); ++j) {
        out = io::write_shortest(out, block(k, j));
        *out++ = ',';
      }
    if (out == row) ++out;
    out[-1] = '\n';  // in place of the last comma
  }
  return out;
}

// Writes the CSV text of a header and columns of numbers, each in its shortest exact form, to
// `path`. The columns come as blocks side by side, so that t and the values of a series need not
// be copied into one matrix. The header is the first piece of the text, then each chunk of
// kChunkRows rows one piece, formatted and written by the threads in turn into buffers of their
// own that they reuse, so the text is never held whole (tens of MB for 10⁶ samples, whose
// allocation and first touch would cost as much as formatting them).
void write_csv_text(const fs::path& path, const std::vector<std::string>& header,
                    const std::vector<Eigen::Map<const Matrix>>& blocks, Eigen::Index rows) {
  const std::size_t row_chars = header.size() * (io::kMaxShortestChars + 1) + 1;
  const std::string header_text = fmt::format("{}\n", fmt::join(header, ","));
  const auto chunks = static_cast<std::size_t>((rows + kChunkRows - 1) / kChunkRows);
  io::write_text_file(path, chunks + 1, threads_for(rows),
                      [&](std::size_t piece, std::string& buffer) -> std::string_view {
                        if (piece == 0) return header_text;
                        const Eigen::Index first = Eigen::Index(piece - 1) * kChunkRows;
                        const Eigen::Index last = std::min(rows, first + kChunkRows);
                        // Grown once, never shrunk: a resize after each chunk would zero the buffer
                        // again.
                        const std::size_t room = static_cast<std::size_t>(last - first) * row_chars;
                        if (buffer.size() < room) buffer.resize(room);
                        const char* end = format_rows(blocks, first, last, buffer.data());
                        return {buffer.data(), static_cast<std::size_t>(end - buffer.data())};
                      });
}

// InvalidArgument unless every name can stand in a header row (no comma, no line break).
void require_csv_names(const fs::path& path, const std::vector<std::string>& names) {
  for (const auto& name : names)
    require(name.find_first_of(",\r\n") == std::string::npos,
            "{}: column name '{}' cannot be written to CSV (it holds a comma or a line break)",
            io::display(path), name);
}

void write_csv_atomically(const fs::path& path, const std::vector<std::string>& header,
                          const std::vector<Eigen::Map<const Matrix>>& blocks, Eigen::Index rows) {
  write_atomically(
      path, [&](const fs::path& temporary) { write_csv_text(temporary, header, blocks, rows); });
}

}  // namespace

TimeSeries read_csv(const fs::path& path, std::string_view first_column) {
  const io::MappedFile file(path);
  const std::string_view text = file.bytes();
  const char* const begin = text.data();
  // Trailing blank lines (and the last line's trailing blanks) hold no data.
  const char* end = begin + text.size();
  while (end != begin && (is_blank(end[-1]) || end[-1] == '\n')) --end;
  require<FileError>(end != begin,
                     "{}: no data rows (the file is empty; expected a header 't,name1,...' and "
                     "one row per sample)",
                     io::display(path));
  const char* header_end = std::find(begin, end, '\n');
  const std::vector<std::string> names = header_names(
      path, std::string_view(begin, static_cast<std::size_t>(header_end - begin)), first_column);
  require<FileError>(header_end != end, "{}: no data rows after the header", io::display(path));
  const RowParts parts(header_end + 1, end, threads_for_bytes(end - header_end));
  Vector t(parts.samples());
  Matrix values(parts.samples(), std::ssize(names) - 1);
  if (const char* row = parse_data(parts, t, values)) {
    const char* row_end = std::find(row, end, '\n');
    const auto line = static_cast<std::size_t>(std::count(begin, row, '\n')) + 1;
    throw_row_error(path, line, std::string_view(row, static_cast<std::size_t>(row_end - row)),
                    names);
  }
  try {
    return TimeSeries(std::move(t), std::move(values),
                      std::vector<std::string>(names.begin() + 1, names.end()));
  } catch (const InvalidArgument& error) {
    throw FileError(
        fmt::format("{}: {} (sample k is on line k + 1)", io::display(path), error.what()));
  }
}

void write_csv(const fs::path& path, const std::vector<std::string>& header,
               const Matrix& columns) {
  require(std::ssize(header) == columns.cols(), "{}: {} column names for {} columns",
          io::display(path), header.size(), columns.cols());
  require_csv_names(path, header);
  const Eigen::Map<const Matrix> all(columns.data(), columns.rows(), columns.cols());
  write_csv_atomically(path, header, {all}, columns.rows());
}

void write_csv(const fs::path& path, const TimeSeries& series) {
  require_csv_names(path, series.names());
  std::vector<std::string> header{"t"};
  header.insert(header.end(), series.names().begin(), series.names().end());
  const Eigen::Index rows = series.samples();
  write_csv_atomically(path, header,
                       {Eigen::Map<const Matrix>(series.t().data(), rows, 1),
                        Eigen::Map<const Matrix>(series.values().data(), rows, series.channels())},
                       rows);
}

}  // namespace quell
