// Named matrices in .mat or .json files, the format chosen by the file extension.
#include "quell/io/matrix_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <vector>

#include "file_content.hpp"
#include "quell/base/error.hpp"
#include "quell/io/atomic_file.hpp"

namespace quell {
namespace io {

MatrixFormat matrix_format(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension == ".mat") return MatrixFormat::mat;
  if (extension == ".json") return MatrixFormat::json;
  throw FileError(fmt::format("{}: unsupported extension '{}' (expected .mat or .json)",
                              display(path), extension));
}

FileContent read_file_content(const std::filesystem::path& path) {
  return matrix_format(path) == MatrixFormat::mat ? read_mat_file(path) : read_json_file(path);
}

void write_file_content(const std::filesystem::path& path,
                        const std::map<std::string, Matrix>& matrices, const StringLists& strings,
                        const StructSet& structs) {
  const MatrixFormat format = matrix_format(path);
  write_atomically(path, [&](const std::filesystem::path& temporary) {
    if (format == MatrixFormat::mat)
      write_mat_file(temporary, matrices, strings, structs);
    else
      write_json_file(temporary, matrices, strings, structs);
  });
}

}  // namespace io

MatrixSet read_matrices(const std::filesystem::path& path) {
  return io::read_file_content(path).matrices;
}

const MatrixEntry& require_matrix(const MatrixSet& set, const std::string& name,
                                  const std::filesystem::path& path, std::string_view expected) {
  const auto found = set.find(name);
  if (found != set.end()) return found->second;
  std::vector<std::string> names;
  for (const auto& [present, entry] : set) names.push_back(present);
  const std::string held = names.empty() ? "it holds no numeric variables"
                                         : fmt::format("it holds {}", fmt::join(names, ", "));
  throw FileError(fmt::format("{}: missing variable '{}' ({})", io::display(path), name,
                              expected.empty() ? held : expected));
}

void write_matrices(const std::filesystem::path& path, const std::map<std::string, Matrix>& set) {
  io::write_file_content(path, set, {});
}

}  // namespace quell
