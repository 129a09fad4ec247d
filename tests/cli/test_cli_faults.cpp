// Fault injection at the CLI's boundaries (issue 24): an allocation that fails (the address space
// limited with RLIMIT_AS, setrlimit(2)), a disk that fills while a report is written (a tmpfs of
// a few MB in a private mount namespace, unshare(1)), and SIGINT / SIGKILL in the middle of
// `quell run`. The oracle is the contract of docs/architecture.md, "Failure": one line on stderr
// and exit 2, the outputs complete or absent, nothing earlier destroyed, no temporary left but a
// killed process's (which the next run removes).
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_fixture.hpp"

extern char** environ;

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// How long a `quell run` may take to reach the stage at which a test interrupts it (the release
// build needs ~0.3 s, the sanitizer build ~100 times more on a loaded machine).
constexpr auto kStageTimeout = std::chrono::seconds(300);

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The names in `dir` (hidden ones included), sorted.
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class CliFaultTest : public CliTest {
 protected:
  // Runs `script` with sh in the test directory; `quell` in it is the executable under test.
  CliResult shell(const std::string& script) const {
    const fs::path path = file("script.sh", "quell() { " QUELL_EXE " \"$@\"; }\n" + script);
    return shell_command("sh '" + path.string() + "'");
  }

  // A case whose Newmark reference (stage 3 of 6) takes long: the cantilever's, with a 60 s
  // excitation instead of 0.5 s (2.4 million steps).
  fs::path slow_case() const {
    std::string text = slurp(kSource + "/examples/cantilever/case.yaml");
    const auto replace = [&text](const std::string& from, const std::string& to) {
      const auto at = text.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
    };
    replace("source: cantilever_modes.csv",
            "source: " + kSource + "/examples/cantilever/cantilever_modes.csv");
    replace("duration: 0.5", "duration: 60");
    return file("slow.yaml", text);
  }

  // Starts `quell run CASE -o out` in the test directory (stderr to run.err) and returns its
  // process id once its stderr shows `stage` (e.g. "[3/6]"), i.e. once it is writing.
  pid_t start_run_until(const fs::path& case_file, const std::string& stage) const {
    const fs::path err = dir_ / "run.err";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const std::string out = (dir_ / "out").string();
    std::vector<std::string> args = {QUELL_EXE, "run", case_file.string(), "-o", out};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    // The default actions of the signals sent (a test runner may have started with SIGINT
    // ignored, which the child would inherit, and quell keeps an ignored signal ignored).
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
    pid_t pid = 0;
    EXPECT_EQ(posix_spawn(&pid, QUELL_EXE, &actions, &attributes, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    const auto deadline = std::chrono::steady_clock::now() + kStageTimeout;
    while (slurp(err).find(stage) == std::string::npos) {
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        ADD_FAILURE() << "quell run ended before " << stage << ": " << slurp(err);
        return 0;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        ADD_FAILURE() << "quell run did not reach " << stage;
        return pid;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return pid;
  }

  // Sends `signal` to `pid` and returns its wait status.
  static int interrupt(pid_t pid, int signal) {
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
  }
};

// RLIMIT_AS of 1 GiB (`ulimit -v`) against 9e8 samples of white noise (7.2 GB of doubles, below
// the excitation's limit of 1e9 samples): operator new throws std::bad_alloc, which the CLI's top
// level turns into one line and exit 2; no output file. AddressSanitizer reserves terabytes of
// shadow memory (an address-space limit stops it before main) and aborts on a failed allocation
// instead of throwing, so the sanitizer build skips this test.
TEST_F(CliFaultTest, AllocationThatFailsIsOneLineAndExit2) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer aborts on a failed allocation (no std::bad_alloc)";
#endif
  const CliResult run =
      shell("ulimit -v 1048576\nquell excite white --fs 1e6 --duration 900 -o big.csv\n");
  EXPECT_EQ(run.status, 2) << run.err;
  ASSERT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_THAT(run.err, StartsWith("quell: error: out of memory"));
  EXPECT_FALSE(fs::exists(dir_ / "big.csv"));
}

// A 12 MB tmpfs holds one cantilever run (7.6 MB) but not a second beside it: the second run into
// the same directory fails with ENOSPC while writing its report; the first run's files are
// untouched (the same results.json), no temporary is left, and the message is one line that
// says the disk is full. Skipped where unshare(1) cannot make a user and mount namespace.
TEST_F(CliFaultTest, FullDiskLeavesTheEarlierRunWhole) {
  if (shell_command("unshare -rm true").status != 0)
    GTEST_SKIP() << "no user + mount namespace (unshare -rm) here";
  const std::string script =
      "set -u\nmkdir disk\n"
      "unshare -rm sh -c '\n"
      "  quell() { " QUELL_EXE
      " \"$@\"; }\n"
      "  mount -t tmpfs -o size=12m tmpfs disk || exit 90\n"
      "  quell run " +
      kSource +
      "/examples/cantilever/case.yaml -o disk/out"
      " >/dev/null 2>first.err || exit 91\n"
      "  sha256sum disk/out/results.json > before.sum\n"
      "  quell run " +
      kSource +
      "/examples/cantilever/case.yaml -o disk/out"
      " >/dev/null 2>second.err\n"
      "  echo status $?\n"
      "  ls -A disk\n"
      "  sha256sum disk/out/results.json | cmp -s - before.sum && echo same\n"
      "'\n";
  const CliResult run = shell(script);
  if (run.status == 90) GTEST_SKIP() << "mount -t tmpfs not permitted in the namespace";
  ASSERT_EQ(run.status, 0) << run.out << slurp(dir_ / "first.err");
  EXPECT_EQ(lines_of(run.out), (std::vector<std::string>{"status 2", "out", "same"})) << run.out;
  const std::vector<std::string> err = lines_of(slurp(dir_ / "second.err"));
  ASSERT_FALSE(err.empty());
  EXPECT_THAT(err.back(), StartsWith("quell: error: "));
  EXPECT_THAT(err.back(), HasSubstr("No space left on device"));
  for (const std::string& line : err)
    EXPECT_TRUE(line.starts_with("run: [") || line == err.back()) << line;
}

// SIGINT while the Newmark reference runs: exit 130 (128 + SIGINT), one line that says so, the
// earlier complete run in `out` left as it was (the same results.json), and no temporary
// directory beside it.
TEST_F(CliFaultTest, SigintRemovesTheTemporaryAndKeepsTheEarlierRun) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(quell("run '" + kSource + "/examples/cantilever/case.yaml' -o out").status, 0);
  const std::string before = slurp(out / "results.json");
  const pid_t pid = start_run_until(slow_case(), "[3/6]");
  ASSERT_GT(pid, 0);
  const int status = interrupt(pid, SIGINT);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  const std::vector<std::string> err = lines_of(slurp(dir_ / "run.err"));
  ASSERT_FALSE(err.empty());
  EXPECT_EQ(err.back(), "quell: interrupted (SIGINT): " + out.string() + " left as it was");
  EXPECT_EQ(slurp(out / "results.json"), before);
  EXPECT_THAT(names_in(dir_), ::testing::Not(::testing::Contains(StartsWith(".out.tmp-"))));
}

// SIGKILL cannot be caught: the killed run leaves its temporary directory ".out.tmp-PID-..."
// and nothing at `out` (no earlier run here); the next run into `out` completes and removes the
// dead process's temporary.
TEST_F(CliFaultTest, SigkillLeavesOnlyATemporaryThatTheNextRunRemoves) {
  const pid_t pid = start_run_until(slow_case(), "[3/6]");
  ASSERT_GT(pid, 0);
  const int status = interrupt(pid, SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status));
  const std::vector<std::string> left = names_in(dir_);
  EXPECT_THAT(left, ::testing::Contains(StartsWith(".out.tmp-" + std::to_string(pid) + "-")));
  EXPECT_THAT(left, ::testing::Not(::testing::Contains("out")));
  ASSERT_EQ(quell("run '" + kSource + "/examples/cantilever/case.yaml' -o out").status, 0);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "results.json"));
  EXPECT_THAT(names_in(dir_), ::testing::Not(::testing::Contains(StartsWith(".out.tmp-"))));
}

}  // namespace
}  // namespace quell
