// quell run: one case file (docs/case-file.md) from the model to a report — the study module
// (quell/study/run_study.hpp) runs the stages, printing one line per stage, and the report module
// (quell/report/write_report.hpp) writes report.html, results.json, the models and the series.
// Everything is written into a temporary directory next to OUT and moved into place at the end
// (one atomic rename or exchange, quell/io/atomic_file.hpp), so OUT never holds a half-written
// run: an error or SIGINT/SIGTERM/SIGHUP removes the temporary directory (interrupt_cleanup.hpp),
// and the temporary directories that a killed run left (named with its process id) are removed
// by the next run into the same OUT.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/report/write_report.hpp"
#include "quell/study/case_reader.hpp"
#include "quell/study/run_study.hpp"
#include "work_directory.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string case_file;
  std::string output;
};

void run(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const study::StudySpec spec = study::read_case_file(options.case_file);
  const fs::path out = options.output;
  const int stages = study::stage_count(spec) + 1;  // and the report
  write_directory(out, [&](const fs::path& dir) {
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
  });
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
