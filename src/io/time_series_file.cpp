// Time series in CSV, .npy (numpy.lib.format) and .mat (MathWorks, "MAT-File Format") files, one
// table layout in all three: t in the first column, one column per channel. The .npy columns
// are read straight into t and the values, and written from them, without a copy into one
// matrix.
#include "quell/io/time_series_file.hpp"

#include <fmt/format.h>

#include <map>
#include <optional>
#include <string_view>

#include "file_content.hpp"
#include "npy_format.hpp"
#include "quell/base/error.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/npy.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;

// Channel names of a file that holds none.
constexpr std::string_view kDefaultPrefix = "x";

// The TimeSeries of t and values, its checks reported as the file's.
TimeSeries series_of(const fs::path& path, Vector t, Matrix values,
                     std::optional<std::vector<std::string>> names) {
  try {
    if (!names) return TimeSeries(std::move(t), std::move(values), kDefaultPrefix);
    return TimeSeries(std::move(t), std::move(values), std::move(*names));
  } catch (const InvalidArgument& error) {
    throw FileError(fmt::format("{}: {}", io::display(path), error.what()));
  }
}

TimeSeries read_npy_series(const fs::path& path) {
  io::NpyReader reader = io::open_npy(path);
  const auto [rows, cols] = std::pair(reader.layout.rows, reader.layout.cols);
  require<FileError>(cols >= 1, "{}: .npy data: 'shape' ({}, {}) has no column t",
                     io::display(path), rows, cols);
  Vector t(rows);
  Matrix values(rows, cols - 1);
  std::vector<double*> columns{t.data()};
  for (Eigen::Index j = 0; j < values.cols(); ++j) columns.push_back(values.col(j).data());
  io::read_npy_columns(reader, path, columns);
  return series_of(path, std::move(t), std::move(values), std::nullopt);
}

TimeSeries read_mat_series(const fs::path& path) {
  io::FileContent content = io::read_mat_file(path);
  const Matrix& data =
      require_matrix(content.matrices, "data", path,
                     "a time series needs 'data', samples × (1 + channels) with t first, and "
                     "optionally 'names'")
          .value;
  require<FileError>(data.rows() >= 1 && data.cols() >= 1,
                     "{}: 'data' is {}×{}, expected samples × (1 + channels)", io::display(path),
                     data.rows(), data.cols());
  std::optional<std::vector<std::string>> names;
  if (const auto found = content.strings.find("names"); found != content.strings.end()) {
    const auto& all = found->second;
    require<FileError>(std::ssize(all) == data.cols(),
                       "{}: 'names' has {} entries, expected {} (one per column of 'data')",
                       io::display(path), all.size(), data.cols());
    require<FileError>(all.front() == "t", "{}: 'names' starts with '{}', expected 't'",
                       io::display(path), all.front());
    names.emplace(all.begin() + 1, all.end());
  }
  return series_of(path, data.col(0), data.rightCols(data.cols() - 1), std::move(names));
}

// `columns` with its names in the .mat layout (uncompressed: see the header).
void write_mat_table(const fs::path& path, const std::vector<std::string>& header, Matrix columns) {
  std::map<std::string, Matrix> matrices;
  matrices.emplace("data", std::move(columns));
  write_atomically(path, [&](const fs::path& temporary) {
    io::write_mat_file(temporary, matrices, {{"names", header}}, {}, io::MatCompression::none);
  });
}

}  // namespace

TimeSeriesFormat time_series_format(const fs::path& path) {
  const std::string extension = path.extension().string();
  if (extension == ".npy") return TimeSeriesFormat::npy;
  if (extension == ".mat") return TimeSeriesFormat::mat;
  return TimeSeriesFormat::csv;
}

TimeSeries read_time_series(const fs::path& path) {
  switch (time_series_format(path)) {
    case TimeSeriesFormat::npy:
      return read_npy_series(path);
    case TimeSeriesFormat::mat:
      return read_mat_series(path);
    case TimeSeriesFormat::csv:
      break;
  }
  return read_csv(path);
}

void write_time_series(const fs::path& path, const TimeSeries& series) {
  const Eigen::Index rows = series.samples();
  switch (time_series_format(path)) {
    case TimeSeriesFormat::npy:
      write_atomically(path, [&](const fs::path& temporary) {
        io::write_npy_columns(
            temporary, rows,
            {Eigen::Map<const Matrix>(series.t().data(), rows, 1),
             Eigen::Map<const Matrix>(series.values().data(), rows, series.channels())});
      });
      return;
    case TimeSeriesFormat::mat: {
      std::vector<std::string> header{"t"};
      header.insert(header.end(), series.names().begin(), series.names().end());
      Matrix columns(rows, series.channels() + 1);
      columns << series.t(), series.values();
      write_mat_table(path, header, std::move(columns));
      return;
    }
    case TimeSeriesFormat::csv:
      break;
  }
  write_csv(path, series);
}

void write_table(const fs::path& path, const std::vector<std::string>& header,
                 const Matrix& columns) {
  const TimeSeriesFormat format = time_series_format(path);
  if (format == TimeSeriesFormat::csv) return write_csv(path, header, columns);
  require(std::ssize(header) == columns.cols(), "{}: {} column names for {} columns",
          io::display(path), header.size(), columns.cols());
  if (format == TimeSeriesFormat::npy)
    write_npy(path, columns);
  else
    write_mat_table(path, header, columns);
}

}  // namespace quell
