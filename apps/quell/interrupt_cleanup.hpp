// Removing a command's temporary output when the process is interrupted (SIGINT, SIGTERM,
// SIGHUP), so that a run stopped with Ctrl-C leaves neither a partial output nor its temporary
// directory. The handler only writes the signal's number to a pipe (the self-pipe trick: write(2)
// is async-signal-safe, POSIX.1-2017 2.4.3); a thread reading the pipe does the cleanup in a
// normal context. A handler, not sigwait with blocked signals: threads that libraries start
// before main (OpenBLAS's pool) would not have the signals blocked and would take them.
#pragma once

#include <csignal>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>

namespace quell::cli {

// While an InterruptCleanup lives, SIGINT, SIGTERM and SIGHUP remove `temporary` (the whole
// directory) unless commit() has moved it into place, print "quell: interrupted (SIG...): OUTPUT
// left as it was" (or "is complete") on stderr and end the process with 128 + the signal number
// (the shell's convention); a signal that the process ignored when it started (nohup, a
// background job of a script) stays ignored. The destructor restores the earlier handlers. One per
// process at a time (a signal handler has no context but a global: the pipe's write end); not
// copyable. Throws FileError when the pipe or the handlers cannot be set up.
class InterruptCleanup {
 public:
  InterruptCleanup(std::filesystem::path temporary, std::filesystem::path output);
  ~InterruptCleanup();
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;

  // Runs `move_into_place` (which must move the temporary to the output) so that a signal waits
  // until it is done; after it, a signal leaves the output and ends the process.
  void commit(const std::function<void()>& move_into_place);

 private:
  void wait_for_signal();

  std::filesystem::path temporary_;
  std::filesystem::path output_;
  int pipe_[2] = {-1, -1};
  struct sigaction previous_[3] = {};
  std::mutex commit_mutex_;
  bool committed_ = false;  // guarded by commit_mutex_
  std::thread waiter_;
};

}  // namespace quell::cli
