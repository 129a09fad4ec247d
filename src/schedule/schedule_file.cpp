// The schedule file (docs/schedule.md "The schedule file"): a ScheduledController as JSON — the
// grid, the signals, and per grid point the aligned design plant and the LQG gains — written
// atomically and read back to the bit.
#include "quell/schedule/schedule_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "quell/base/error.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/io/json_value.hpp"

namespace quell {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormat = "quell-schedule";
constexpr int kVersion = 1;

json point_json(const ScheduledController& c, std::size_t i) {
  const StateSpace& p = c.plants[i];
  return {{"values", grid_point(c.grid, i)}, {"A", json_matrix(p.A())}, {"B", json_matrix(p.B())},
          {"C", json_matrix(p.C())},         {"D", json_matrix(p.D())}, {"K", json_matrix(c.K[i])},
          {"L", json_matrix(c.L[i])}};
}

// The reader's view of one field: the file and the field's path for messages.
struct Field {
  const fs::path& file;
  std::string name;

  Field operator[](const std::string& member) const { return {file, name + "." + member}; }
  Field operator[](std::size_t i) const { return {file, fmt::format("{}[{}]", name, i)}; }
  [[noreturn]] void fail(const std::string& what) const {
    throw FileError(fmt::format("{}: {} {}", file.string(), name, what));
  }
};

const json& member(const json& object, const Field& where, const std::string& key) {
  if (!object.is_object() || !object.contains(key)) where[key].fail("is missing");
  return object.at(key);
}

double number(const json& value, const Field& where) {
  if (!value.is_number()) where.fail(fmt::format("is {}, expected a number", value.type_name()));
  const double x = value.get<double>();
  if (!std::isfinite(x)) where.fail("is not finite");
  return x;
}

const json& array(const json& value, const Field& where) {
  if (!value.is_array()) where.fail(fmt::format("is {}, expected an array", value.type_name()));
  return value;
}

std::vector<double> numbers(const json& value, const Field& where) {
  std::vector<double> out;
  for (std::size_t i = 0; i < array(value, where).size(); ++i)
    out.push_back(number(value[i], where[i]));
  return out;
}

std::vector<std::string> strings(const json& value, const Field& where) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < array(value, where).size(); ++i) {
    if (!value[i].is_string()) where[i].fail("is not a string");
    out.push_back(value[i].get<std::string>());
  }
  return out;
}

// A matrix as arrays of rows, of the size the signals ask (an empty dimension: []).
Matrix matrix(const json& rows, const Field& where, Eigen::Index r, Eigen::Index c) {
  array(rows, where);
  const auto expected = [&] { return fmt::format("expected {}x{}", r, c); };
  if (r == 0 || c == 0) {
    if (!rows.empty() && !(rows.size() == static_cast<std::size_t>(r) &&
                           std::all_of(rows.begin(), rows.end(),
                                       [](const json& row) { return row == json::array(); })))
      where.fail(fmt::format("is not empty, {}", expected()));
    return Matrix::Zero(r, c);
  }
  if (rows.size() != static_cast<std::size_t>(r))
    where.fail(fmt::format("has {} rows, {}", rows.size(), expected()));
  Matrix M(r, c);
  for (Eigen::Index i = 0; i < r; ++i) {
    const std::vector<double> row = numbers(rows[i], where[static_cast<std::size_t>(i)]);
    if (row.size() != static_cast<std::size_t>(c))
      where[static_cast<std::size_t>(i)].fail(
          fmt::format("has {} entries, {}", row.size(), expected()));
    for (Eigen::Index j = 0; j < c; ++j) M(i, j) = row[static_cast<std::size_t>(j)];
  }
  return M;
}

json parse_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(fmt::format("{}: cannot open", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::parse_error& e) {
    throw FileError(fmt::format("{}: JSON syntax error at byte {}", path.string(), e.byte));
  }
}

struct Signals {
  std::vector<std::string> inputs, outputs, states;
  double Ts = 0.0;
};

Signals read_signals(const json& root, const Field& top) {
  const auto names = [&](const char* key) { return strings(member(root, top, key), top[key]); };
  return {names("inputs"), names("outputs"), names("states"),
          number(member(root, top, "Ts"), top["Ts"])};
}

Eigen::Index count(const std::vector<std::string>& names) {
  return static_cast<Eigen::Index>(names.size());
}

StateSpace read_plant(const json& point, const Field& at, const Signals& s) {
  const Eigen::Index nx = count(s.states), nu = count(s.inputs), ny = count(s.outputs);
  const auto get = [&](const char* key, Eigen::Index r, Eigen::Index c) {
    return matrix(member(point, at, key), at[key], r, c);
  };
  StateSpace p(get("A", nx, nx), get("B", nx, nu), get("C", ny, nx), get("D", ny, nu), s.Ts);
  return std::move(p).with_state_names(s.states).with_input_names(s.inputs).with_output_names(
      s.outputs);
}

ScheduledController read_controller(const json& root, const fs::path& path) {
  const Field top{path, "schedule"};
  const json& format = member(root, top, "format");
  if (format != kFormat)
    top["format"].fail(fmt::format("is {}, expected \"{}\"", format.dump(), kFormat));
  const json& version = member(root, top, "version");
  if (version != kVersion)
    top["version"].fail(fmt::format("is {}, expected {}", version.dump(), kVersion));
  ScheduledController c;
  c.grid.variables = strings(member(root, top, "variables"), top["variables"]);
  const json& values = array(member(root, top, "values"), top["values"]);
  for (std::size_t k = 0; k < values.size(); ++k)
    c.grid.values.push_back(numbers(values[k], top["values"][k]));
  check_grid(c.grid);
  const Signals s = read_signals(root, top);
  const json& points = array(member(root, top, "points"), top["points"]);
  const std::size_t n = grid_points(c.grid);
  if (points.size() != n)
    top["points"].fail(
        fmt::format("has {} points, expected {} (one per grid point)", points.size(), n));
  const Eigen::Index nx = count(s.states), nu = count(s.inputs), ny = count(s.outputs);
  for (std::size_t i = 0; i < n; ++i) {
    const Field at = top["points"][i];
    if (numbers(member(points[i], at, "values"), at["values"]) != grid_point(c.grid, i))
      at["values"].fail(fmt::format("is not grid point {} ({})", i,
                                    format_grid_values(c.grid, grid_point(c.grid, i))));
    c.plants.push_back(read_plant(points[i], at, s));
    c.K.push_back(matrix(member(points[i], at, "K"), at["K"], nu, nx));
    c.L.push_back(matrix(member(points[i], at, "L"), at["L"], nx, ny));
  }
  check_schedule(c);
  return c;
}

}  // namespace

void write_schedule(const ScheduledController& c, const fs::path& path) {
  check_schedule(c);
  const StateSpace& first = c.plants.front();
  json points = json::array();
  for (std::size_t i = 0; i < c.plants.size(); ++i) points.push_back(point_json(c, i));
  const json root{{"format", kFormat},
                  {"version", kVersion},
                  {"variables", c.grid.variables},
                  {"values", c.grid.values},
                  {"Ts", first.Ts()},
                  {"inputs", first.input_names()},
                  {"outputs", first.output_names()},
                  {"states", first.state_names()},
                  {"points", points}};
  write_text_atomically(path, root.dump() + "\n");
}

ScheduledController read_schedule(const fs::path& path) {
  const json root = parse_file(path);
  try {
    return read_controller(root, path);
  } catch (const InvalidArgument& e) {
    throw FileError(fmt::format("{}: {}", path.string(), e.what()));
  }
}

}  // namespace quell
