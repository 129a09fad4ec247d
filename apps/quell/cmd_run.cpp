// quell run: one case file (docs/case-file.md) from the model to a report — the study module
// (quell/study/run_study.hpp) runs the stages, printing one line per stage, and the report module
// (quell/report/write_report.hpp) writes report.html, results.json, the models and the series.
// Everything is written into a temporary directory next to OUT and moved into place at the end
// (one atomic rename or exchange, quell/io/atomic_file.hpp), so OUT never holds a half-written
// run: an error or SIGINT/SIGTERM/SIGHUP removes the temporary directory (interrupt_cleanup.hpp),
// and the temporary directories that a killed run left (named with its process id) are removed
// by the next run into the same OUT.
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <system_error>

#include "commands.hpp"
#include "interrupt_cleanup.hpp"
#include "quell/base/error.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/report/write_report.hpp"
#include "quell/study/case_reader.hpp"
#include "quell/study/run_study.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string case_file;
  std::string output;
};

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

// A fresh sibling directory of `out` for the run.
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

void run(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const study::StudySpec spec = study::read_case_file(options.case_file);
  const fs::path out = options.output;
  const fs::path dir = work_directory(out);
  InterruptCleanup interrupt(dir, out);
  const int stages = study::stage_count(spec) + 1;  // and the report
  try {
    const study::StudyResult result =
        study::run_study(spec, [stages](const study::StageProgress& p) {
          fmt::print(stderr, "run: [{}/{}] {}\n", p.index, stages, p.name);
        });
    fmt::print(stderr, "run: [{}/{}] report\n", stages, stages);
    try {
      report::write_report(result, dir);
    } catch (const Error& e) {
      throw FileError(fmt::format("{}: report: {}", spec.file, e.what()));
    }
    interrupt.commit([&] { replace_directory(dir, out); });
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    throw;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(stderr, "run: done in {:.1f} s\n", seconds);
  fmt::print("{}\n", (out / "report.html").string());
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand(
      "run", "run a case file end to end and write the report (docs/case-file.md)");
  command->add_option("CASE", options->case_file, "case file (.yaml)")->required();
  command->add_option("-o,--output", options->output, "output directory (replaced)")->required();
  command->callback([options] { run(*options); });
}

}  // namespace quell::cli
