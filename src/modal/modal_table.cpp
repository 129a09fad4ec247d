// Modal tables in CSV: natural frequencies and mass-normalized mode rows at named DOFs, one row
// per mode, as the tables of thesis Appendix J (and the A, B, C matrices of Appendices K-M,
// eqs. 3-32 to 3-35) give them. Numbers are parsed with std::from_chars (locale independent).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>

#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/base/utf8.hpp"
#include "quell/modal/modal_import.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;

using text::trimmed;

// The fields of a line, trimmed.
std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> fields = text::split(line, separator);
  for (auto& field : fields) field = trimmed(field);
  return fields;
}

struct Table {
  const fs::path& path;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string_view>> rows;  // rows[i] is file line i + 2
};

double number(const Table& table, std::size_t row, std::size_t column) {
  const std::string_view text = table.rows[row][column];
  std::string_view digits = text.size() > 1 && text.front() == '+' ? text.substr(1) : text;
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  require<FileError>(
      !digits.empty() && error == std::errc() && end == digits.data() + digits.size(),
      "{}:{}: column '{}': expected a number, got '{}'", table.path.string(), row + 2,
      table.columns[column], text);
  require<FileError>(std::isfinite(value), "{}:{}: column '{}': expected a finite number, got '{}'",
                     table.path.string(), row + 2, table.columns[column], text);
  return value;
}

std::optional<std::size_t> find_column(const Table& table, std::string_view name) {
  const auto it = std::find(table.columns.begin(), table.columns.end(), name);
  if (it == table.columns.end()) return std::nullopt;
  return std::size_t(it - table.columns.begin());
}

Table parse_table(const fs::path& path, const std::vector<std::string_view>& lines) {
  require<FileError>(lines.size() >= 2, "{}: expected a header row and at least one mode, got {}",
                     path.string(), lines.empty() ? "an empty file" : "only a header");
  Table table{path, {}, {}};
  for (const auto name : split(lines[0], ',')) {
    require<FileError>(!name.empty(), "{}:1: column {}: expected a name, got an empty field",
                       path.string(), table.columns.size() + 1);
    require<FileError>(!find_column(table, name), "{}:1: column '{}' appears twice", path.string(),
                       name);
    table.columns.emplace_back(name);
  }
  for (std::size_t i = 1; i < lines.size(); ++i) {
    table.rows.push_back(split(lines[i], ','));
    require<FileError>(table.rows.back().size() == table.columns.size(),
                       "{}:{}: expected {} fields (as the header), got {}", path.string(), i + 1,
                       table.columns.size(), table.rows.back().size());
  }
  return table;
}

// ω of every row, from `omega_rad_s` or `f_hz`: finite, ≥ 0, ascending.
Eigen::VectorXd frequencies(const Table& table, std::size_t column, double to_rad_s) {
  Eigen::VectorXd omega(Eigen::Index(table.rows.size()));
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const double value = number(table, i, column);
    require<FileError>(value >= 0.0, "{}:{}: column '{}': expected a frequency >= 0, got {}",
                       table.path.string(), i + 2, table.columns[column], value);
    if (i > 0)  // (require evaluates its message arguments: never index i − 1 at i = 0)
      require<FileError>(value * to_rad_s >= omega(Eigen::Index(i) - 1),
                         "{}:{}: column '{}': expected ascending frequencies, got {} after {}",
                         table.path.string(), i + 2, table.columns[column], value,
                         table.rows[i - 1][column]);
    omega(Eigen::Index(i)) = value * to_rad_s;
  }
  return omega;
}

Eigen::VectorXd frequency_column(const Table& table) {
  const auto omega = find_column(table, "omega_rad_s");
  const auto hz = find_column(table, "f_hz");
  require<FileError>(omega.has_value() != hz.has_value(),
                     "{}:1: expected exactly one frequency column 'omega_rad_s' or 'f_hz', got {}",
                     table.path.string(),
                     omega ? "both" : fmt::format("columns {}", fmt::join(table.columns, ", ")));
  return omega ? frequencies(table, *omega, 1.0) : frequencies(table, *hz, 2.0 * std::numbers::pi);
}

void check_mode_numbers(const Table& table) {
  const auto column = find_column(table, "mode");
  if (!column) return;
  for (std::size_t i = 0; i < table.rows.size(); ++i)
    require<FileError>(number(table, i, *column) == double(i + 1),
                       "{}:{}: column 'mode': expected {}, got '{}'", table.path.string(), i + 2,
                       i + 1, table.rows[i][*column]);
}

bool is_participation_column(const ModalTableOptions& options, const std::string& name) {
  return std::any_of(options.participation.begin(), options.participation.end(),
                     [&](const auto& entry) { return entry.second == name; });
}

std::vector<DofSource> default_dofs(const Table& table, const ModalTableOptions& options) {
  const std::vector<std::string>& ignore = options.ignore;
  std::vector<DofSource> dofs;
  for (const auto& name : table.columns) {
    const bool reserved = name == "mode" || name == "omega_rad_s" || name == "f_hz" ||
                          std::find(ignore.begin(), ignore.end(), name) != ignore.end() ||
                          is_participation_column(options, name);
    if (!reserved) dofs.push_back({name, name});
  }
  require<FileError>(!dofs.empty(), "{}:1: expected at least one DOF column, got columns {}",
                     table.path.string(), fmt::join(table.columns, ", "));
  return dofs;
}

Eigen::MatrixXd dof_rows(const Table& table, const std::vector<DofSource>& dofs) {
  Eigen::MatrixXd rows(Eigen::Index(dofs.size()), Eigen::Index(table.rows.size()));
  for (std::size_t d = 0; d < dofs.size(); ++d) {
    const auto column = find_column(table, dofs[d].source);
    require<FileError>(column.has_value(), "{}:1: DOF '{}': expected a column '{}', got columns {}",
                       table.path.string(), dofs[d].name, dofs[d].source,
                       fmt::join(table.columns, ", "));
    for (std::size_t i = 0; i < table.rows.size(); ++i)
      rows(Eigen::Index(d), Eigen::Index(i)) = number(table, i, *column);
  }
  return rows;
}

// The model with the participation columns of `options` attached.
ModalModel with_participation(ModalModel model, const Table& table,
                              const ModalTableOptions& options) {
  for (const auto& [direction, source] : options.participation) {
    const auto column = find_column(table, source);
    require<FileError>(column.has_value(),
                       "{}:1: participation factors of {}: expected a column '{}', got columns {}",
                       table.path.string(), direction, source, fmt::join(table.columns, ", "));
    Eigen::RowVectorXd gamma(Eigen::Index(table.rows.size()));
    for (std::size_t i = 0; i < table.rows.size(); ++i)
      gamma(Eigen::Index(i)) = number(table, i, *column);
    model = model.with_participation(direction, std::move(gamma));
  }
  return model;
}

std::vector<std::string> names_of(const std::vector<DofSource>& dofs) {
  std::vector<std::string> names;
  for (const auto& dof : dofs) names.push_back(dof.name);
  return names;
}

}  // namespace

DofSource parse_dof_source(std::string_view text) {
  const auto equals = text.find('=');
  const std::string name(trimmed(text.substr(0, equals)));
  const std::string source =
      equals == std::string_view::npos ? name : std::string(trimmed(text.substr(equals + 1)));
  require(!name.empty(), "DOF '{}': expected NAME or NAME=SOURCE, got an empty name", text);
  require(!source.empty(), "DOF '{}': expected NAME or NAME=SOURCE, got an empty source", text);
  return {name, source};
}

ModalModel read_modal_table(const fs::path& path, const ModalTableOptions& options) {
  const std::string content = read_text_file(path);
  // Its lines and fields are echoed in messages: text that is not UTF-8 is refused first.
  require<FileError>(is_valid_utf8(content), "{}: not UTF-8 text", path.string());
  const Table table = parse_table(path, text::lines(content));
  check_mode_numbers(table);
  Eigen::VectorXd omega = frequency_column(table);
  const std::vector<DofSource> dofs =
      options.dofs.empty() ? default_dofs(table, options) : options.dofs;
  Eigen::MatrixXd rows = dof_rows(table, dofs);
  try {
    return with_participation(ModalModel(std::move(omega), names_of(dofs), std::move(rows)), table,
                              options);
  } catch (const InvalidArgument& error) {  // e.g. two DOFs with the same name
    throw FileError(fmt::format("{}: {}", path.string(), error.what()));
  }
}

ModalModel modal_model(const ModalModel& imported, const std::vector<std::string>& dof_names,
                       Eigen::Index modes) {
  require(modes >= 0 && modes <= imported.modes(),
          "modal_model: modes: expected 0 (all) to {}, got {}", imported.modes(), modes);
  const Eigen::Index count = modes == 0 ? imported.modes() : modes;
  Eigen::MatrixXd rows(Eigen::Index(dof_names.size()), count);
  for (std::size_t d = 0; d < dof_names.size(); ++d)
    rows.row(Eigen::Index(d)) = imported.row(dof_names[d]).head(count);
  ModalModel model(imported.omega().head(count), dof_names, std::move(rows));
  for (const auto& [direction, gamma] : imported.participations())
    model = model.with_participation(direction, gamma.head(count));
  return model;
}

}  // namespace quell
