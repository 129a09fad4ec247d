// Sweeps of a case file's study over a grid (include/quell/sweep/, docs/sweep.md), as `quell
// sweep` runs them on a thread pool, with the records returned instead of written to a result
// store: the same points (Cartesian, or seeded Monte Carlo), the same values per point; and the
// report of a stored sweep (quell/report/sweep_report.hpp), as `quell sweep report` writes it.
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/function.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "quell/base/text.hpp"
#include "quell/linalg/blas_threads.hpp"
#include "quell/report/sweep_report.hpp"
#include "quell/sweep/point_record.hpp"
#include "quell/sweep/result_store.hpp"
#include "quell/sweep/run_sweep.hpp"
#include "quell/sweep/sweep_grid.hpp"
#include "quell/sweep/sweep_variable.hpp"
#include "quell/sweep/worst_point.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

// OpenBLAS on one thread for the lifetime of the object, the count before restored after (also
// when the sweep throws).
class BlasThreads {
 public:
  BlasThreads() : before_(blas_threads()) {
    if (before_ > 0) (void)set_blas_threads(1);
  }
  ~BlasThreads() {
    if (before_ > 0) (void)set_blas_threads(before_);
  }
  BlasThreads(const BlasThreads&) = delete;
  BlasThreads& operator=(const BlasThreads&) = delete;

 private:
  int before_;
};

// A finished sweep: the grid's variables and one record per point, in point order.
struct SweepRun {
  std::vector<std::string> variables;
  std::string description;
  std::vector<sweep::PointRecord> records;
};

sweep::SweepGrid grid_of(const std::vector<std::string>& over, std::size_t samples,
                         std::uint64_t seed) {
  std::vector<sweep::SweepVariable> variables;
  for (const std::string& text : over) variables.push_back(sweep::parse_sweep_variable(text));
  return samples > 0 ? sweep::monte_carlo_grid(variables, samples, seed)
                     : sweep::cartesian_grid(variables);
}

SweepRun run(const std::string& path, const std::vector<std::string>& over, std::size_t samples,
             std::uint64_t seed, int threads,
             const std::function<void(std::size_t, std::size_t)>& progress) {
  nb::gil_scoped_release released;
  const sweep::SweepCase sweep_case{.text = read_text_file(path, "case file"), .source = path};
  const sweep::SweepGrid grid = grid_of(over, samples, seed);
  sweep::check_points(sweep_case, grid);
  std::vector<std::int64_t> points(static_cast<std::size_t>(grid.values.rows()));
  for (std::size_t k = 0; k < points.size(); ++k) points[k] = static_cast<std::int64_t>(k);
  // As `quell sweep`: OpenBLAS on one thread while the points run, so a point's values do not
  // depend on the pool (and equal the CLI's); the process's own count is given back after.
  const BlasThreads one_thread;
  SweepRun result{.variables = grid.paths, .description = grid.description, .records = {}};
  std::function<void(const sweep::SweepProgress&)> report;
  if (progress)
    report = [&progress](const sweep::SweepProgress& p) {
      nb::gil_scoped_acquire held;
      progress(p.done, p.total);
    };
  sweep::run_sweep(
      sweep_case, grid, points, {.threads = threads},
      [&](sweep::PointRecord record) { result.records.push_back(std::move(record)); }, report);
  std::sort(result.records.begin(), result.records.end(),
            [](const auto& a, const auto& b) { return a.point < b.point; });
  return result;
}

// The record as a dict: point, swept (the values by path), every scalar and array column by name
// (None where the study does not compute it), tracked_kinds (a list of str), error ("" when the
// point ran) and seconds.
nb::dict record_dict(const sweep::PointRecord& record, const std::vector<std::string>& variables) {
  nb::dict d;
  d["point"] = record.point;
  nb::dict swept;
  for (std::size_t i = 0; i < variables.size(); ++i) swept[variables[i].c_str()] = record.swept[i];
  d["swept"] = swept;
  for (std::size_t c = 0; c < sweep::kScalarColumns.size(); ++c) {
    const std::string name(sweep::kScalarColumns[c]);
    d[name.c_str()] = record.scalars[c] ? nb::cast(*record.scalars[c]) : nb::none();
  }
  for (std::size_t c = 0; c < sweep::kArrayColumns.size(); ++c) {
    const std::string name(sweep::kArrayColumns[c]);
    d[name.c_str()] = nb::cast(record.arrays[c]);
  }
  d["tracked_kinds"] = nb::cast(record.tracked_kinds);
  d["error"] = record.error;
  d["seconds"] = record.seconds;
  return d;
}

// The report of the store at `path` into the existing directory `dir`, as `quell sweep report`.
report::SweepReport sweep_report(const std::filesystem::path& path,
                                 const std::filesystem::path& dir,
                                 const std::vector<std::string>& quantities,
                                 std::optional<double> effort_limit) {
  const sweep::ResultStore store = sweep::ResultStore::open(path);
  return report::write_sweep_report(
      store.identity(), store.records(),
      {.quantities = quantities, .quantity = {.effort_limit = effort_limit}}, dir);
}

}  // namespace

void bind_sweep(nb::module_& m) {
  m.def(
      "_sweep",
      [](const std::string& path, const std::vector<std::string>& over, std::size_t samples,
         std::uint64_t seed, int threads,
         const std::function<void(std::size_t, std::size_t)>& progress) {
        const SweepRun result = run(path, over, samples, seed, threads, progress);
        nb::list records;
        for (const sweep::PointRecord& record : result.records)
          records.append(record_dict(record, result.variables));
        return nb::make_tuple(result.description, records);
      },
      "path"_a, "over"_a, "samples"_a = 0, "seed"_a = 1, "threads"_a = 1, "progress"_a = nb::none(),
      "Runs the case's study at every point of the grid of `over` ('PATH=a:step:b' or "
      "'PATH=v1,v2,...', dotted case-file paths) or at `samples` seeded random points, on "
      "`threads` threads: (description, [record dict per point, in point order]). Raises "
      "InvalidArgument / FileError as `quell sweep` for a bad variable or value, before any "
      "point runs.");

  nb::class_<sweep::WorstPoint>(m, "WorstPoint", "The worst point of a sweep for one quantity.")
      .def_ro("point", &sweep::WorstPoint::point, "the row of the grid")
      .def_ro("swept", &sweep::WorstPoint::swept, "its swept values, in the store's order")
      .def_ro("value", &sweep::WorstPoint::value, "the quantity there");
  nb::class_<report::SweepFigure>(m, "SweepFigure", "A figure of a sweep report.")
      .def_ro("file", &report::SweepFigure::file, "the SVG in the report directory")
      .def_ro("quantity", &report::SweepFigure::quantity, "'modal_map' for the modal map")
      .def_ro("caption", &report::SweepFigure::caption)
      .def_ro("worst", &report::SweepFigure::worst, "None for the modal map")
      .def_ro("worst_text", &report::SweepFigure::worst_text);
  nb::class_<report::SweepReport>(m, "SweepReport",
                                  "The figures of a sweep report and its warnings.")
      .def_ro("figures", &report::SweepReport::figures)
      .def_ro("warnings", &report::SweepReport::warnings, "each figure not drawn, and why");
  m.def("sweep_report", &sweep_report, "store"_a, "dir"_a,
        "quantities"_a = std::vector<std::string>(), "effort_limit"_a = nb::none(),
        nb::call_guard<nb::gil_scoped_release>(),
        "The report of the result store `store` (quell sweep -o) into the existing directory "
        "`dir`: one figure per quantity (empty: the default ones) with its worst point, the "
        "modal map and results.json, as `quell sweep report`. Raises InvalidArgument for an "
        "unknown quantity (before anything is written), FileError for a bad store, a file that "
        "cannot be written or gnuplot missing.");
}

}  // namespace quell::python
