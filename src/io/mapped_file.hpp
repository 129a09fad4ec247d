// Private to the io module: the bytes of a file mapped read-only into memory (POSIX mmap), for the
// readers of large text files: the page cache is read in place, without a copy into a buffer
// that would first have to be allocated and zeroed. A file that cannot be mapped (a pipe, an
// empty file) is read into memory instead. As with any reader of a mapped file, another process
// that truncates the file while it is read makes the reading process fail (SIGBUS).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace quell::io {

class MappedFile {
 public:
  // FileError "FILE: cannot open (reason)" (also for a directory), "FILE: read error".
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return bytes_; }

 private:
  void* map_ = nullptr;
  std::size_t size_ = 0;
  std::string copy_;  // the content when the file is not mapped
  std::string_view bytes_;
};

}  // namespace quell::io
