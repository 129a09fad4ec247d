// Cleanup of a temporary output on SIGINT/SIGTERM/SIGHUP (interrupt_cleanup.hpp): the self-pipe
// trick (D. J. Bernstein; the handler's write(2) is async-signal-safe, POSIX.1-2017 2.4.3) and a
// thread that reads the pipe.
#include "interrupt_cleanup.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "quell/base/error.hpp"

namespace quell::cli {
namespace {

constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};
constexpr char kQuit = 0;  // the destructor's byte: no signal has number 0

// The write end of the live InterruptCleanup's pipe (-1: none), the handler's only context.
std::atomic<int> signal_pipe{-1};

extern "C" void on_signal(int signal) {
  const int saved = errno;
  const char byte = static_cast<char>(signal);
  [[maybe_unused]] const ssize_t written = ::write(signal_pipe.load(), &byte, 1);
  errno = saved;
}

}  // namespace

InterruptCleanup::InterruptCleanup(std::filesystem::path temporary, std::filesystem::path output)
    : temporary_(std::move(temporary)), output_(std::move(output)) {
  require<FileError>(::pipe2(pipe_, O_CLOEXEC) == 0, "{}: cannot watch for interrupts ({})",
                     output_.string(), std::strerror(errno));
  signal_pipe.store(pipe_[1]);
  waiter_ = std::thread([this] { wait_for_signal(); });
  struct sigaction action = {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (int k = 0; k < 3; ++k) {
    sigaction(kSignals[k], &action, &previous_[k]);
    // A signal the parent ignores (nohup, a background job of a script) stays ignored.
    if (previous_[k].sa_handler == SIG_IGN) sigaction(kSignals[k], &previous_[k], nullptr);
  }
}

InterruptCleanup::~InterruptCleanup() {
  for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &previous_[k], nullptr);
  [[maybe_unused]] const ssize_t written = ::write(pipe_[1], &kQuit, 1);
  waiter_.join();
  signal_pipe.store(-1);
  ::close(pipe_[0]);
  ::close(pipe_[1]);
}

void InterruptCleanup::commit(const std::function<void()>& move_into_place) {
  const std::lock_guard lock(commit_mutex_);
  move_into_place();
  committed_ = true;
}

void InterruptCleanup::wait_for_signal() {
  char signal = kQuit;
  while (::read(pipe_[0], &signal, 1) < 0 && errno == EINTR) {
  }
  if (signal == kQuit) return;
  const std::lock_guard lock(commit_mutex_);
  if (!committed_) {
    // The command may still be writing into the directory: remove until nothing is left.
    std::error_code ec;
    for (int attempt = 0; attempt < 100 && std::filesystem::exists(temporary_, ec); ++attempt)
      std::filesystem::remove_all(temporary_, ec);
  }
  fmt::print(stderr, "quell: interrupted (SIG{}): {} {}\n", sigabbrev_np(signal), output_.string(),
             committed_ ? "is complete" : "left as it was");
  std::fflush(stderr);
  ::_exit(128 + signal);
}

}  // namespace quell::cli
