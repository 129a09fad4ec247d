// Private to the io module: whole text files out, with errors that name the file (they are read
// with quell::text::read_file).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace quell::io {

// Writes `text` to `path` (not atomically; callers wrap it in write_atomically); FileError
// "FILE: cannot create (reason)" or "FILE: write error (reason)".
void write_text_file(const std::filesystem::path& path, std::string_view text);

// The same for a text made in `pieces` consecutive pieces by `threads` threads (a long text need
// not be held in memory whole): thread t makes pieces t, t + threads, t + 2·threads, … with
// make(k, buffer), each into a buffer of its own that it reuses, and writes each piece at its
// place in the file, known as soon as the piece before it is made (pwrite(2)), while the other
// threads make theirs. The write-back of each piece to the disk starts at once (Linux
// sync_file_range(2)), so that the fsync of write_atomically has little left to wait for. An
// exception of `make` stops every thread and is rethrown once they have stopped.
using MakePiece = std::function<std::string_view(std::size_t piece, std::string& buffer)>;
void write_text_file(const std::filesystem::path& path, std::size_t pieces, int threads,
                     const MakePiece& make);

}  // namespace quell::io
