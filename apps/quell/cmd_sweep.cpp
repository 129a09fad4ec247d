// quell sweep: a case file's study over a grid of its numeric fields (docs/sweep.md) — the sweep
// module (quell/sweep/run_sweep.hpp) runs the points on a thread pool and the result store
// (quell/sweep/result_store.hpp) keeps each finished point in its own SQLite transaction, so that
// a sweep killed at any moment (Ctrl-C, SIGKILL, a node lost) is continued with --resume;
// `quell sweep export` writes the store as CSV, `quell sweep merge` joins the stores of shards,
// `quell sweep report` draws its heat maps, worst points and modal map
// (quell/report/sweep_report.hpp).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/base/utf8.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/linalg/blas_threads.hpp"
#include "quell/report/sweep_report.hpp"
#include "quell/sweep/csv_export.hpp"
#include "quell/sweep/hdf5_export.hpp"
#include "quell/sweep/merge_stores.hpp"
#include "quell/sweep/mpi_sweep.hpp"
#include "quell/sweep/result_store.hpp"
#include "quell/sweep/run_sweep.hpp"
#include "quell/sweep/shard.hpp"
#include "work_directory.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;

// Progress lines at most this often (and after the last point).
constexpr double kProgressInterval = 1.0;  // s

struct SweepCommandOptions {
  std::string case_file;
  std::vector<std::string> over;
  std::optional<std::size_t> samples;
  std::uint64_t seed = 1;
  std::string output;
  int threads = 0;  // 0: every core
  bool resume = false;
  std::string shard;
  bool json = false;
};

struct ExportOptions {
  std::string store;
  std::string csv;
  std::string hdf5;
  bool json = false;
};

struct ReportOptions {
  std::string store;
  std::string dir;
  std::vector<std::string> quantities;
  std::optional<double> effort_limit;
  bool json = false;
};

struct MergeOptions {
  std::string output;
  std::vector<std::string> parts;
  bool json = false;
};

sweep::SweepGrid sweep_grid(const SweepCommandOptions& options) {
  std::vector<sweep::SweepVariable> variables;
  for (const std::string& text : options.over)
    variables.push_back(sweep::parse_sweep_variable(text));
  return options.samples ? sweep::monte_carlo_grid(variables, *options.samples, options.seed)
                         : sweep::cartesian_grid(variables);
}

// The store to write into: a new one, or with --resume the existing one of the same sweep.
sweep::ResultStore open_store(const SweepCommandOptions& options,
                              const sweep::StoreIdentity& identity) {
  const fs::path path = options.output;
  std::error_code ec;
  if (!fs::exists(path, ec)) return sweep::ResultStore::create(path, identity);
  require<FileError>(options.resume,
                     "{}: exists already: give --resume to continue that sweep, or another -o",
                     path.string());
  sweep::ResultStore store = sweep::ResultStore::open(path);
  sweep::check_same_sweep(path, store.identity(), identity);
  return store;
}

// The points of this run: those of the shard that the store does not hold yet.
std::vector<std::int64_t> remaining_points(const std::vector<std::int64_t>& shard,
                                           const std::vector<std::int64_t>& completed) {
  std::vector<std::int64_t> points;
  std::set_difference(shard.begin(), shard.end(), completed.begin(), completed.end(),
                      std::back_inserter(points));
  return points;
}

std::string duration_text(double seconds) {
  if (seconds < 60) return fmt::format("{:.0f} s", seconds);
  if (seconds < 3600)
    return fmt::format("{:.0f} min {:02.0f} s", std::floor(seconds / 60), std::fmod(seconds, 60));
  return fmt::format("{:.0f} h {:02.0f} min", std::floor(seconds / 3600),
                     std::fmod(seconds, 3600) / 60);
}

void print_progress(const sweep::SweepProgress& p) {
  const double rate = p.elapsed > 0 ? double(p.done) / p.elapsed : 0.0;
  const std::string eta =
      rate > 0 ? duration_text(double(p.total - p.done) / rate) : std::string("unknown");
  fmt::print(stderr, "sweep: {}/{} points ({} failed), {:.2f} points/s, ETA {}\n", p.done, p.total,
             p.failed, rate, eta);
}

// What every way of running a sweep sets up first (each MPI rank too).
struct SweepSetup {
  sweep::SweepCase sweep_case;
  sweep::SweepGrid grid;
  sweep::Shard shard;
  sweep::StoreIdentity identity;
};

SweepSetup sweep_setup(const SweepCommandOptions& options) {
  require(!options.case_file.empty(),
          "sweep: the CASE file is missing (quell sweep CASE --over PATH=LIST -o OUT.db)");
  require(!options.output.empty(), "sweep: -o OUT.db (the result store) is missing");
  require(options.threads >= 0, "--threads {}: expected 1 or more (0: every core)",
          options.threads);
  SweepSetup s{.sweep_case = {.text = read_text_file(options.case_file, "case file"),
                              .source = options.case_file},
               .grid = sweep_grid(options),
               .shard = options.shard.empty() ? sweep::Shard{} : sweep::parse_shard(options.shard)};
  s.identity = {.case_file = options.case_file,
                .case_hash = sweep::case_hash(s.sweep_case),
                .grid = s.grid.description,
                .variables = s.grid.paths,
                .points = s.grid.values.rows(),
                .shard = options.shard.empty() ? std::string() : sweep::shard_text(s.shard)};
  return s;
}

// The writer's part: the store opened (after every point was checked: check_points), the
// points still to run.
struct SweepWriter {
  sweep::ResultStore store;
  std::vector<std::int64_t> points;
};

SweepWriter sweep_writer(const SweepCommandOptions& options, const SweepSetup& s) {
  sweep::ResultStore store = open_store(options, s.identity);
  std::vector<std::int64_t> points =
      remaining_points(sweep::shard_points(s.shard, s.grid.values.rows()), store.completed());
  return {std::move(store), std::move(points)};
}

// Runs the writer's points with `execute(points, on_point, progress)`, printing the progress
// and the summary.
template <class Execute>
void run_and_report(const SweepCommandOptions& options, const SweepSetup& s, SweepWriter& writer,
                    const std::string& workers, Execute execute) {
  const auto start = std::chrono::steady_clock::now();
  fmt::print(stderr, "sweep: {} points of {} to run ({}), {}, into {}\n", writer.points.size(),
             s.grid.values.rows(), s.grid.description, workers, writer.store.path().string());
  double last_print = -kProgressInterval;
  sweep::SweepProgress final;
  execute(
      writer.points, [&](sweep::PointRecord record) { writer.store.write(record); },
      [&](const sweep::SweepProgress& p) {
        final = p;
        if (p.elapsed - last_print < kProgressInterval && p.done < p.total) return;
        last_print = p.elapsed;
        print_progress(p);
      });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t stored = writer.store.completed().size();
  fmt::print(stderr, "sweep: done in {:.1f} s: {} points run, {} failed, {} of {} in {}\n", seconds,
             final.done, final.failed, stored, s.grid.values.rows(), writer.store.path().string());
  if (options.json)
    print_json({{"store", writer.store.path().string()},
                {"points", s.grid.values.rows()},
                {"run", final.done},
                {"failed", final.failed},
                {"stored", stored},
                {"workers", workers},
                {"seconds", seconds},
                {"points_per_second", seconds > 0 ? double(final.done) / seconds : 0.0}});
}

void run_threads(const SweepCommandOptions& options) {
  const SweepSetup s = sweep_setup(options);
  sweep::check_points(s.sweep_case, s.grid);
  SweepWriter writer = sweep_writer(options, s);
  const int threads = options.threads > 0 ? options.threads
                                          : int(std::max(1u, std::thread::hardware_concurrency()));
  run_and_report(options, s, writer, fmt::format("{} thread{}", threads, threads == 1 ? "" : "s"),
                 [&](const auto& points, const auto& on_point, const auto& progress) {
                   sweep::run_sweep(s.sweep_case, s.grid, points, {.threads = threads}, on_point,
                                    progress);
                 });
}

// Under mpirun: every rank sets up (rank 0 also checks every point) and the ranks agree, or
// all stop with rank 0's one message; then rank 0 opens the store (the ranks agree again: a
// refused store stops them all), dispatches and writes, and the others work. Returns the exit
// status of a rank > 0 that stops without a message (rank 0 prints it).
int run_mpi(const SweepCommandOptions& options) {
  const sweep::MpiSession mpi;
  constexpr int kBadInput = 2;
  std::optional<SweepSetup> s;
  sweep::RankSetup rank;
  try {
    require(options.shard.empty(), "--shard {}: not under mpirun (the ranks share the grid)",
            options.shard);
    s = sweep_setup(options);
    if (mpi.rank() == 0) sweep::check_points(s->sweep_case, s->grid);
    rank = {.case_file = s->identity.case_file,
            .case_hash = s->identity.case_hash,
            .grid = s->identity.grid};
  } catch (const Error& e) {
    rank.error = e.what();
  }
  std::optional<SweepWriter> writer;
  for (const bool store_step : {false, true}) {
    if (store_step && mpi.rank() == 0) {
      try {
        writer = sweep_writer(options, *s);
      } catch (const Error& e) {
        rank.error = e.what();
      }
    }
    const std::string verdict = sweep::mpi_agreement(mpi, rank);
    if (verdict.empty()) continue;
    // Every rank exits for it, and the launcher ends the job at the first that does: rank 0
    // prints the one message before any rank leaves (a worker leaving first could end rank 0
    // unprinted, as CliSweepMpiTest.RanksThatDisagreeOnTheCaseFile... saw under load).
    if (mpi.rank() == 0) fmt::print(stderr, "quell: error: {}\n", valid_utf8(verdict));
    mpi.barrier();
    return kBadInput;
  }
  const sweep::SweepOptions threads{.threads = std::max(1, options.threads)};
  if (mpi.rank() != 0) {
    sweep::run_sweep_mpi(mpi, s->sweep_case, s->grid, {}, threads, [](sweep::PointRecord) {});
    return 0;
  }
  try {
    run_and_report(options, *s, *writer,
                   fmt::format("{} MPI ranks (rank 0 writes, {} run points)", mpi.size(),
                               std::max(1, mpi.size() - 1)),
                   [&](const auto& points, const auto& on_point, const auto& progress) {
                     sweep::run_sweep_mpi(mpi, s->sweep_case, s->grid, points, threads, on_point,
                                          progress);
                   });
  } catch (const std::exception& e) {
    // The workers wait for rank 0: end them all, with the message of what went wrong.
    fmt::print(stderr, "quell: error: {}\n", valid_utf8(e.what()));
    mpi.abort(kBadInput);
  }
  return 0;
}

// Under an MPI launcher, `quell` (without MPI in its process: src/sweep/CMakeLists.txt) becomes
// `quell-mpi` beside it with the same arguments and environment — execv keeps the process and its
// launcher's variables, by which MPI_Init finds the rank (the wrapper-script pattern of mpirun).
// Returns when there is no quell-mpi; throws FileError when it cannot be started.
void become_quell_mpi() {
  std::error_code error;
  const fs::path mpi = fs::read_symlink("/proc/self/exe", error).parent_path() / "quell-mpi";
  if (error || !fs::exists(mpi, error)) return;
  std::ifstream in("/proc/self/cmdline", std::ios::binary);  // size 0 to stat: read to the end
  const std::string command_line{std::istreambuf_iterator<char>(in), {}};
  std::vector<std::string> arguments;
  for (std::size_t start = 0; start < command_line.size();) {
    const std::size_t end = std::min(command_line.find('\0', start), command_line.size());
    arguments.emplace_back(command_line.substr(start, end - start));
    start = end + 1;
  }
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  ::execv(mpi.c_str(), argv.data());
  throw FileError(fmt::format("{}: cannot start it under the MPI launcher ({})", mpi.string(),
                              std::strerror(errno)));
}

void run(const SweepCommandOptions& options) {
  // One BLAS thread per worker: the pool or the ranks are the parallelism, and the records are
  // then the same bits however the sweep runs (quell/linalg/blas_threads.hpp).
  (void)set_blas_threads(1);
  if (!sweep::started_by_mpi_launcher()) {
    run_threads(options);
    return;
  }
  if (!sweep::mpi_available()) become_quell_mpi();
  require(sweep::mpi_available(),
          "quell was built without MPI: run the sweep without mpirun, or split it with --shard "
          "i/N and quell sweep merge");
  if (const int status = run_mpi(options); status != 0) std::exit(status);
}

void run_export(const ExportOptions& options) {
  require(!options.csv.empty() || !options.hdf5.empty(),
          "sweep export: give --csv FILE, --hdf5 FILE or both");
  const sweep::ResultStore store = sweep::ResultStore::open(options.store);
  const std::vector<sweep::PointRecord> records = store.records();
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> files;
  if (!options.csv.empty()) {
    write_text_atomically(options.csv, sweep::csv_table(store.identity().variables, records));
    files.push_back(options.csv);
  }
  if (!options.hdf5.empty()) {
    sweep::write_hdf5_export(options.hdf5, store.identity(), records);
    files.push_back(options.hdf5);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::int64_t missing = store.identity().points - std::int64_t(records.size());
  fmt::print(stderr, "sweep export: {} rows{} written to {} in {:.3f} s\n", records.size(),
             missing > 0 ? fmt::format(" ({} points of the grid not run yet)", missing) : "",
             fmt::join(files, " and "), seconds);
  if (options.json) {
    nlohmann::json summary{
        {"rows", records.size()}, {"points", store.identity().points}, {"missing", missing}};
    if (!options.csv.empty()) summary["csv"] = options.csv;
    if (!options.hdf5.empty()) summary["hdf5"] = options.hdf5;
    print_json(summary);
  }
}

void run_report(const ReportOptions& options) {
  const sweep::ResultStore store = sweep::ResultStore::open(options.store);
  const std::vector<sweep::PointRecord> records = store.records();
  const report::SweepReportOptions report_options{
      .quantities = options.quantities, .quantity = {.effort_limit = options.effort_limit}};
  for (const std::string& name : options.quantities)
    (void)sweep::sweep_quantity(name, report_options.quantity);  // refused before DIR is made
  const auto start = std::chrono::steady_clock::now();
  // written beside DIR and moved into place whole, as quell run does (work_directory.hpp)
  const fs::path out = options.dir;
  report::SweepReport r;
  write_directory(out, [&](const fs::path& dir) {
    r = report::write_sweep_report(store.identity(), records, report_options, dir);
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& w : r.warnings) fmt::print(stderr, "sweep report: warning: {}\n", w);
  for (const report::SweepFigure& f : r.figures)
    if (f.worst) fmt::print(stderr, "sweep report: {}\n", f.worst_text);
  fmt::print(stderr, "sweep report: {} figures of {} points in {:.2f} s into {}\n",
             r.figures.size(), records.size(), seconds, options.dir);
  if (options.json)
    print_json({{"dir", options.dir},
                {"figures", r.figures.size()},
                {"warnings", r.warnings},
                {"points", records.size()},
                {"seconds", seconds}});
}

void run_merge(const MergeOptions& options) {
  const std::vector<fs::path> parts(options.parts.begin(), options.parts.end());
  const sweep::MergeSummary summary = sweep::merge_stores(parts, options.output);
  fmt::print(stderr, "sweep merge: {} of {} points into {}{}\n", summary.merged, summary.points,
             options.output,
             summary.missing.empty() ? "" : fmt::format(" ({} missing)", summary.missing.size()));
  if (options.json)
    print_json({{"store", options.output},
                {"points", summary.points},
                {"merged", summary.merged},
                {"missing", summary.missing}});
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "sweep",
      "run a case file's study over a grid of its fields into a result store (docs/sweep.md)");
  command->add_option("CASE", options->case_file, "case file (.yaml)");
  command
      ->add_option("--over", options->over,
                   "PATH=LIST: a numeric field of the case (model.zeta, excitation.sines[0][1]) "
                   "and its values a:step:b or v1,v2,... (deg: in degrees); repeat for a grid")
      ->expected(1)
      ->take_all();
  command
      ->add_option("--samples", options->samples,
                   "N seeded uniform random points in the ranges instead of the grid")
      ->check(CLI::PositiveNumber);
  command->add_option("--seed", options->seed, "seed of --samples")->capture_default_str();
  command->add_option("-o,--output", options->output, "the result store (SQLite, .db)");
  command->add_option("--threads", options->threads, "threads (default: every core)");
  command->add_flag("--resume", options->resume,
                    "continue the sweep in OUT.db (of the same case and grid)");
  command->add_option("--shard", options->shard,
                      "i/N: only the points k with k mod N = i (merge the stores afterwards)");
  command->add_flag("--json", options->json, "print the summary as one JSON object");

  auto export_options = std::make_shared<ExportOptions>();
  CLI::App* export_command =
      command->add_subcommand("export", "write a result store as CSV or HDF5, one row per point");
  export_command->add_option("STORE", export_options->store, "the result store (.db)")->required();
  export_command->add_option("--csv", export_options->csv, "the CSV file to write");
  export_command->add_option("--hdf5", export_options->hdf5,
                             "the HDF5 file to write (docs/sweep-store.md)");
  export_command->add_flag("--json", export_options->json, "print the summary as one JSON object");
  export_command->callback([export_options] { run_export(*export_options); });

  auto merge_options = std::make_shared<MergeOptions>();
  CLI::App* merge = command->add_subcommand("merge", "join the stores of shards into one");
  merge->add_option("OUT", merge_options->output, "the merged store to create (.db)")->required();
  merge->add_option("PARTS", merge_options->parts, "the stores of the shards")->required();
  merge->add_flag("--json", merge_options->json, "print the summary as one JSON object");
  merge->callback([merge_options] { run_merge(*merge_options); });

  auto report_options = std::make_shared<ReportOptions>();
  CLI::App* report_command = command->add_subcommand(
      "report", "draw a result store's heat maps, worst points and modal map (docs/sweep.md)");
  report_command->add_option("STORE", report_options->store, "the result store (.db)")->required();
  report_command->add_option("-o,--output", report_options->dir, "the report directory")
      ->required();
  report_command
      ->add_option("--quantity", report_options->quantities,
                   "a recorded scalar (rms_closed, gamma, …) or rms_reduction_db, effort_ratio; "
                   "repeat (default: rms_reduction_db rms_closed peak_effort gamma "
                   "worst_pole_margin, and effort_ratio with --effort-limit)")
      ->expected(1)
      ->take_all();
  report_command
      ->add_option("--effort-limit", report_options->effort_limit,
                   "the largest |u| the motors give (N·m for a torque): draws effort_ratio, the "
                   "feasibility")
      ->check(CLI::PositiveNumber);
  report_command->add_flag("--json", report_options->json, "print the summary as one JSON object");
  report_command->callback([report_options] { run_report(*report_options); });

  command->callback([options, export_command, merge, report_command] {
    if (export_command->parsed() || merge->parsed() || report_command->parsed()) return;
    run(*options);
  });
}

}  // namespace quell::cli
