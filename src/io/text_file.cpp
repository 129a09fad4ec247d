// Text files written piece by piece at their offsets (POSIX pwrite(2)), by one thread or a few
// (the chain of offsets: piece k starts where piece k − 1 ends), with the write-back of each
// piece started as it is written (Linux sync_file_range(2), SYNC_FILE_RANGE_WRITE: asynchronous).
// Errors reported with errno's reason.
#include "text_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <exception>
#include <vector>

#include "file_content.hpp"
#include "quell/base/error.hpp"
#include "quell/base/run_tasks.hpp"

namespace quell::io {
namespace {

// Writes all of `text` at `offset` of the file; false (errno set) when the file system refuses.
bool write_at(int descriptor, std::string_view text, off_t offset) {
  while (!text.empty()) {
    const ssize_t written = ::pwrite(descriptor, text.data(), text.size(), offset);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    text.remove_prefix(static_cast<std::size_t>(written));
    offset += written;
  }
  return true;
}

// Where each piece starts: offset[k] is known once `known` exceeds k − 1 (it is set, then
// `known` raised to k, by the thread that made piece k − 1).
class OffsetChain {
 public:
  explicit OffsetChain(std::size_t pieces) : offset_(pieces + 1, 0) {}

  // Waits for the offset of piece k, records that piece k has `size` bytes and returns its
  // offset.
  off_t place(std::size_t k, std::size_t size) {
    for (std::size_t seen = known_.load(std::memory_order_acquire); seen < k;
         seen = known_.load(std::memory_order_acquire))
      known_.wait(seen, std::memory_order_acquire);
    const off_t at = offset_[k];
    offset_[k + 1] = at + static_cast<off_t>(size);
    known_.store(k + 1, std::memory_order_release);
    known_.notify_all();
    return at;
  }

 private:
  std::vector<off_t> offset_;
  std::atomic<std::size_t> known_{0};
};

// What went wrong in one thread: the exception of `make`, or errno of a write.
struct Failure {
  std::exception_ptr exception;
  int write_errno = 0;
};

}  // namespace

void write_text_file(const std::filesystem::path& path, std::string_view text) {
  write_text_file(path, 1, 1, [&](std::size_t, std::string&) { return text; });
}

void write_text_file(const std::filesystem::path& path, std::size_t pieces, int threads,
                     const MakePiece& make) {
  const int descriptor = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  require<FileError>(descriptor >= 0, "{}: cannot create ({})", display(path),
                     std::strerror(errno));
  OffsetChain chain(pieces);
  std::vector<Failure> failures(static_cast<std::size_t>(threads));
  std::atomic<bool> failed{false};
  run_tasks(threads, [&](int t) {
    Failure& failure = failures[std::size_t(t)];
    std::string buffer;
    for (auto k = std::size_t(t); k < pieces; k += std::size_t(threads)) {
      std::string_view piece;
      if (!failed.load(std::memory_order_relaxed)) try {
          piece = make(k, buffer);
        } catch (...) {
          failure.exception = std::current_exception();
          failed = true;
        }
      // Placed even after a failure, so that no thread waits for a piece that is never made.
      const off_t at = chain.place(k, piece.size());
      if (piece.empty() || failed.load(std::memory_order_relaxed)) continue;
      if (!write_at(descriptor, piece, at)) {
        failure.write_errno = errno;
        failed = true;
        continue;
      }
      // A hint: a write-back that cannot start now is the final fsync's to report.
      ::sync_file_range(descriptor, at, static_cast<off_t>(piece.size()), SYNC_FILE_RANGE_WRITE);
    }
  });
  const bool closed = ::close(descriptor) == 0;
  const int close_errno = errno;
  for (const Failure& failure : failures)
    if (failure.exception) std::rethrow_exception(failure.exception);
  for (const Failure& failure : failures)
    require<FileError>(failure.write_errno == 0, "{}: write error ({})", display(path),
                       std::strerror(failure.write_errno));
  require<FileError>(closed, "{}: write error ({})", display(path), std::strerror(close_errno));
}

}  // namespace quell::io
