// Atomic replacement of a file: write a temporary file in the target's directory, fsync(2) it,
// then rename(2) it onto the target (POSIX guarantees that a rename within one file system is
// atomic, so a reader sees either the old file or the complete new one; the fsync before it
// makes a crash after the rename find the new content, not an empty file, ext4's documented
// hazard of rename without fsync). A directory is replaced with Linux's renameat2(2)
// RENAME_EXCHANGE, which swaps two names in one step.
#include "quell/io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <system_error>

#include "quell/base/error.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;

// A name beside the target that no other writer picks: the process id and 64 random bits.
fs::path temporary_beside(const fs::path& target) {
  std::random_device entropy;
  const auto random = (std::uint64_t{entropy()} << 32) | entropy();
  const std::string name =
      fmt::format(".{}.tmp-{}-{:016x}", target.filename().string(), ::getpid(), random);
  return target.parent_path() / name;
}

fs::path directory_of(const fs::path& target) {
  return target.parent_path().empty() ? fs::path(".") : target.parent_path();
}

void require_directory(const fs::path& target) {
  const fs::path directory = directory_of(target);
  std::error_code ec;
  require<FileError>(fs::is_directory(directory, ec),
                     "{}: cannot write: directory '{}' does not exist", target.string(),
                     directory.string());
  require<FileError>(!target.filename().empty(), "{}: cannot write: not a file name",
                     target.string());
}

// fsync(2) of a file or directory; false (errno set) when it cannot be opened or synced.
bool synced(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return ok;
}

}  // namespace

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  require_directory(target);
  const fs::path temporary = temporary_beside(target);
  std::error_code ec;
  try {
    write(temporary);
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
  if (!fs::exists(temporary, ec))
    throw FileError(fmt::format("{}: cannot write: the writer created no file", target.string()));
  if (!synced(temporary)) {
    const std::string reason = std::strerror(errno);
    fs::remove(temporary, ec);
    throw FileError(fmt::format("{}: cannot write ({})", target.string(), reason));
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw FileError(fmt::format("{}: cannot replace ({})", target.string(), ec.message()));
  }
  synced(directory_of(target));  // the rename itself; a directory that cannot be synced is no error
}

void replace_directory(const fs::path& staged, const fs::path& target) {
  std::error_code ec;
  if (!fs::exists(target, ec)) {
    fs::rename(staged, target, ec);
    require<FileError>(!ec, "{}: cannot move the output into place ({})", target.string(),
                       ec.message());
  } else {
    require<FileError>(fs::is_directory(target, ec), "{}: exists and is not a directory",
                       target.string());
    fs::path earlier = staged;  // where the earlier output ends up
    if (::renameat2(AT_FDCWD, staged.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0) {
      // A file system without the exchange (EINVAL, e.g. NFS): the earlier output aside, then
      // the new one in (an instant without `target`, never a mixed one).
      require<FileError>(errno == EINVAL, "{}: cannot replace ({})", target.string(),
                         std::strerror(errno));
      earlier += ".earlier";
      fs::rename(target, earlier, ec);
      require<FileError>(!ec, "{}: cannot replace ({})", target.string(), ec.message());
      fs::rename(staged, target, ec);
      if (ec) {
        std::error_code ignored;
        fs::rename(earlier, target, ignored);
        throw FileError(fmt::format("{}: cannot replace ({})", target.string(), ec.message()));
      }
    }
    fs::remove_all(earlier, ec);
  }
  synced(directory_of(target));
}

void write_text_atomically(const fs::path& target, std::string_view text) {
  write_atomically(target, [&](const fs::path& temporary) {
    std::ofstream out(temporary);
    out << text;
    out.close();
    require<FileError>(bool(out), "{}: cannot write ({})", target.string(), std::strerror(errno));
  });
}

}  // namespace quell
