// Private to the io module: whole text files in and out, with errors that name the file.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace quell::io {

// FileError "FILE: cannot open (reason)" unless the file can be opened for reading.
void require_readable(const std::filesystem::path& path);

// The file's bytes; FileError "FILE: cannot open (reason)" if it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

// Writes `text` to `path` (not atomically; callers wrap it in write_atomically); FileError if
// the file cannot be created or written.
void write_text_file(const std::filesystem::path& path, std::string_view text);

// The same with the text in pieces: `next` is called until it returns an empty piece, and each
// piece is written before the next is asked for (a long text need not be held in memory whole).
void write_text_file(const std::filesystem::path& path,
                     const std::function<std::string_view()>& next);

}  // namespace quell::io
