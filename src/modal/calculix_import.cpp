// Eigenvalues and mode shapes of a CalculiX *FREQUENCY step from its .dat file (CalculiX User's
// Manual, G. Dhondt, sections "*FREQUENCY" and "*NODE PRINT"): the "E I G E N V A L U E   O U T P
// U T" table (mode, eigenvalue ω², ω, f, imaginary part), then per mode a block "E I G E N V A L
// U E    N U M B E R   k" with "displacements (vx,vy,vz) for set S" lines "node ux uy uz".
#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/base/utf8.hpp"
#include "quell/modal/modal_import.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;

struct NodeComponent {
  int node = 0;
  int component = 0;  // 1, 2, 3
};

NodeComponent parse_node_component(const DofSource& dof) {
  std::istringstream in(dof.source);
  std::string node_word, dof_word, rest;
  NodeComponent result;
  in >> node_word >> result.node >> dof_word >> result.component;
  const bool valid = !in.fail() && !(in >> rest) && node_word == "node" && dof_word == "dof" &&
                     result.node >= 1 && result.component >= 1 && result.component <= 3;
  require(valid, "DOF '{}': expected a source 'node N dof D' with N >= 1 and D in 1..3, got '{}'",
          dof.name, dof.source);
  return result;
}

std::vector<std::string> lines_of(const fs::path& path) {
  const std::string content = read_text_file(path);
  // Its lines and fields are echoed in messages: text that is not UTF-8 is refused first.
  require<FileError>(is_valid_utf8(content), "{}: not UTF-8 text", path.string());
  const std::vector<std::string_view> views = text::lines(content);
  return {views.begin(), views.end()};
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> result;
  for (std::string token; in >> token;) result.push_back(std::move(token));
  return result;
}

// The line without blanks, so "E I G E N V A L U E    N U M B E R" reads "EIGENVALUENUMBER".
std::string squeezed(const std::string& line) {
  std::string result;
  for (const char c : line)
    if (c != ' ' && c != '\t' && c != '\r') result += c;
  return result;
}

template <class T>
std::optional<T> parsed(const std::string& token) {
  T value{};
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

struct Reader {
  const fs::path& path;
  const std::vector<std::string>& lines;

  [[noreturn]] void fail(std::size_t line, std::string_view expected) const {
    throw FileError(fmt::format("{}:{}: expected {}, got '{}'", path.string(), line + 1, expected,
                                lines[line]));
  }
  // A line of one integer and `count` finite numbers, or nullopt if its first token is no integer.
  std::optional<std::pair<int, std::vector<double>>> record(std::size_t line, std::size_t count,
                                                            std::string_view expected) const {
    const auto fields = tokens(lines[line]);
    if (fields.empty() || !parsed<int>(fields[0])) return std::nullopt;
    if (fields.size() != count + 1) fail(line, expected);
    std::vector<double> values;
    for (std::size_t j = 1; j < fields.size(); ++j) {
      const auto value = parsed<double>(fields[j]);
      if (!value || !std::isfinite(*value)) fail(line, expected);
      values.push_back(*value);
    }
    return std::pair{*parsed<int>(fields[0]), values};
  }
};

struct Eigenvalues {
  std::vector<double> values;  // ω² of modes 1, 2, ...
  std::size_t end = 0;         // the line after the table
};

Eigenvalues eigenvalue_table(const Reader& reader) {
  std::size_t line = 0;
  while (line < reader.lines.size() && squeezed(reader.lines[line]) != "EIGENVALUEOUTPUT") ++line;
  require<FileError>(line < reader.lines.size(),
                     "{}: expected the eigenvalue output of a *FREQUENCY step ('E I G E N V A L U "
                     "E   O U T P U T'), found none",
                     reader.path.string());
  Eigenvalues table;
  constexpr std::string_view kRow = "'MODE EIGENVALUE OMEGA FREQUENCY IMAGINARY' (5 numbers)";
  for (++line; line < reader.lines.size(); ++line) {
    const auto row = reader.record(line, 4, kRow);
    if (!row && !table.values.empty()) break;
    if (!row) continue;  // the column headings
    if (row->first != int(table.values.size()) + 1)
      reader.fail(line, fmt::format("mode {}", table.values.size() + 1));
    table.values.push_back(row->second[0]);
  }
  require<FileError>(!table.values.empty(), "{}: expected eigenvalue rows after '{}', found none",
                     reader.path.string(), "E I G E N V A L U E   O U T P U T");
  table.end = line;
  return table;
}

using Displacements = std::map<std::pair<int, int>, std::array<double, 3>>;  // (mode, node)

// The printed displacements of every mode of the step, up to the next step's eigenvalue output.
Displacements mode_shapes(const Reader& reader, std::size_t line, std::size_t modes) {
  Displacements shapes;
  int mode = 0;
  constexpr std::string_view kRow = "'NODE UX UY UZ' (4 numbers)";
  for (; line < reader.lines.size(); ++line) {
    const std::string text = squeezed(reader.lines[line]);
    if (text == "EIGENVALUEOUTPUT") break;
    if (text.starts_with("EIGENVALUENUMBER")) {
      const auto number = parsed<int>(text.substr(16));
      if (!number || *number < 1 || std::size_t(*number) > modes)
        reader.fail(line, fmt::format("an eigenvalue number in 1..{}", modes));
      mode = *number;
    } else if (mode > 0 && text.starts_with("displacements(vx,vy,vz)")) {
      bool printed = false;  // a blank line separates the heading from the node lines
      for (++line; line < reader.lines.size(); ++line) {
        if (!printed && tokens(reader.lines[line]).empty()) continue;
        const auto row = reader.record(line, 3, kRow);
        if (!row) break;
        printed = true;
        const bool fresh =
            shapes
                .try_emplace({mode, row->first},
                             std::array{row->second[0], row->second[1], row->second[2]})
                .second;
        if (!fresh)  // e.g. a later static step's output, which has no eigenvalue heading
          reader.fail(line, fmt::format("node {} once per mode, printed again for mode {}",
                                        row->first, mode));
      }
      --line;
    }
  }
  return shapes;
}

std::string printed_nodes(const Displacements& shapes, int mode) {
  std::string nodes;
  for (const auto& [key, values] : shapes)
    if (key.first == mode) nodes += fmt::format("{}{}", nodes.empty() ? "" : ", ", key.second);
  return nodes.empty() ? "none" : nodes;
}

Eigen::VectorXd omega_of(const fs::path& path, const std::vector<double>& eigenvalues,
                         double rigid_tolerance) {
  Eigen::VectorXd omega(Eigen::Index(eigenvalues.size()));
  for (std::size_t k = 0; k < eigenvalues.size(); ++k) {
    const double lambda = eigenvalues[k];
    require<FileError>(lambda >= -rigid_tolerance * rigid_tolerance,
                       "{}: mode {}: expected an eigenvalue >= -rigid_tolerance² = {}, got {}",
                       path.string(), k + 1, -rigid_tolerance * rigid_tolerance, lambda);
    const double w = std::sqrt(std::max(lambda, 0.0));
    omega(Eigen::Index(k)) = w < rigid_tolerance ? 0.0 : w;
  }
  return omega;
}

}  // namespace

ModalModel read_calculix_dat(const fs::path& path, const CalculixOptions& options) {
  require(!options.dofs.empty(), "read_calculix_dat: dofs: expected at least one, got none");
  require(std::isfinite(options.rigid_tolerance) && options.rigid_tolerance >= 0.0,
          "read_calculix_dat: rigid_tolerance: expected finite and >= 0, got {}",
          options.rigid_tolerance);
  std::vector<NodeComponent> sources;
  for (const auto& dof : options.dofs) sources.push_back(parse_node_component(dof));
  const std::vector<std::string> lines = lines_of(path);
  const Reader reader{path, lines};
  const Eigenvalues eigenvalues = eigenvalue_table(reader);
  const Displacements shapes = mode_shapes(reader, eigenvalues.end, eigenvalues.values.size());
  Eigen::MatrixXd rows(Eigen::Index(sources.size()), Eigen::Index(eigenvalues.values.size()));
  std::vector<std::string> names;
  for (std::size_t d = 0; d < sources.size(); ++d) {
    names.push_back(options.dofs[d].name);
    for (int mode = 1; mode <= int(eigenvalues.values.size()); ++mode) {
      const auto it = shapes.find({mode, sources[d].node});
      require<FileError>(it != shapes.end(),
                         "{}: DOF '{}': expected node {} in the displacements of mode {} (*NODE "
                         "PRINT U), got nodes {}",
                         path.string(), names.back(), sources[d].node, mode,
                         printed_nodes(shapes, mode));
      rows(Eigen::Index(d), mode - 1) = it->second[std::size_t(sources[d].component - 1)];
    }
  }
  try {
    return ModalModel(omega_of(path, eigenvalues.values, options.rigid_tolerance), names,
                      std::move(rows));
  } catch (const InvalidArgument& error) {  // duplicate DOF names, unsorted eigenvalues
    throw FileError(fmt::format("{}: {}", path.string(), error.what()));
  }
}

}  // namespace quell
