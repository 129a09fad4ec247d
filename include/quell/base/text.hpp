// Small text helpers shared by quell's readers of line-oriented files (CSV time series, modal
// tables, CalculiX output, YAML and JSON files): trimming, splitting, lines, whole files (the one
// whole-file reader of quell).
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "quell/base/error.hpp"

namespace quell::text {

// `text` without leading and trailing spaces, tabs and carriage returns.
inline std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

// The fields of `line` between separators, as they are (not trimmed); one field for no separator.
inline std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t end = line.find(separator, start);
    fields.push_back(line.substr(start, end - start));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

// The lines of `text` without their line ends (LF or CRLF), trailing blank lines dropped. The
// views point into `text`.
inline std::vector<std::string_view> lines(std::string_view text) {
  std::vector<std::string_view> result = split(text, '\n');
  for (auto& line : result)
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  while (!result.empty() && trimmed(result.back()).empty()) result.pop_back();
  return result;
}

// The number of line breaks ('\n') in `text`, by memchr from line to line (glibc's is vectorized;
// std::count took 4.6 instructions a byte: `quell sim` of a 2·10⁵-row, 15 MB CSV file runs 58M
// fewer instructions with this, callgrind).
inline std::size_t count_line_breaks(std::string_view text) {
  std::size_t count = 0;
  const char* p = text.data();
  const char* const end = p + text.size();
  while (p != end) {
    const void* found = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    if (found == nullptr) break;
    ++count;
    p = static_cast<const char*>(found) + 1;
  }
  return count;
}

}  // namespace quell::text

namespace quell {

// `path` opened for reading (binary); FileError "PATH: cannot open[ the WHAT] (REASON)" otherwise,
// REASON errno's (e.g. "No such file or directory") or "is a directory"; `what` names the kind of
// file in the message ("motor file"), nothing when empty.
inline std::ifstream open_for_reading(const std::filesystem::path& path,
                                      std::string_view what = {}) {
  const std::string kind = what.empty() ? std::string() : fmt::format(" the {}", what);
  std::error_code ec;
  require<FileError>(!std::filesystem::is_directory(path, ec), "{}: cannot open{} (is a directory)",
                     path.string(), kind);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  require<FileError>(in.is_open(), "{}: cannot open{} ({})", path.string(), kind,
                     errno != 0 ? std::strerror(errno) : "unknown reason");
  return in;
}

// The whole file's bytes, in one read of its size (a stream that cannot seek, a pipe, is read
// through its buffer); FileError as open_for_reading, or "PATH: read error".
inline std::string read_text_file(const std::filesystem::path& path, std::string_view what = {}) {
  std::ifstream in = open_for_reading(path, what);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) {
    in.clear();
    std::ostringstream content;
    content << in.rdbuf();
    require<FileError>(!in.bad(), "{}: read error", path.string());
    return std::move(content).str();
  }
  std::string content(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(content.data(), size);
  require<FileError>(in.gcount() == size, "{}: read error", path.string());
  return content;
}

}  // namespace quell
