// The temporary output directories of the CLI's commands (work_directory.hpp).
#include "work_directory.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <random>
#include <system_error>

#include "interrupt_cleanup.hpp"
#include "quell/base/error.hpp"
#include "quell/io/atomic_file.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;

// The prefix of the temporary directories of runs into `out`: ".OUT.tmp-" (then PID-RANDOM).
std::string temporary_prefix(const fs::path& out) {
  return fmt::format(".{}.tmp-", out.filename().string());
}

// Removes the temporary directories of runs into `out` whose process no longer exists (a run
// killed with SIGKILL, or a machine that stopped); a live process's are left alone.
void remove_abandoned(const fs::path& parent, const fs::path& out) {
  const std::string prefix = temporary_prefix(out);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix) || !entry.is_directory(ec)) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      fs::remove_all(entry.path(), ec);
  }
}

// A fresh sibling directory of `out`, after removing those of processes that no longer exist.
fs::path work_directory(const fs::path& out) {
  require<FileError>(!fs::exists(out) || fs::is_directory(out),
                     "{}: exists and is not a directory (the output directory)", out.string());
  const fs::path parent = fs::absolute(out).parent_path();
  require<FileError>(fs::is_directory(parent), "{}: the parent directory {} does not exist",
                     out.string(), parent.string());
  remove_abandoned(parent, out);
  std::random_device device;
  const fs::path dir =
      parent / fmt::format("{}{}-{:08x}", temporary_prefix(out), ::getpid(), device());
  std::error_code ec;
  fs::create_directory(dir, ec);
  require<FileError>(!ec, "{}: cannot write into {}: {}", out.string(), parent.string(),
                     ec.message());
  return dir;
}

}  // namespace

void write_directory(const fs::path& out, const std::function<void(const fs::path&)>& fill) {
  const fs::path dir = work_directory(out);
  InterruptCleanup interrupt(dir, out);
  try {
    fill(dir);
    interrupt.commit([&] { replace_directory(dir, out); });
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    throw;
  }
}

}  // namespace quell::cli
