// Private to the io module: what a matrix file (.mat or .json) holds, read and written by the
// format readers (json_file.cpp, mat_file.cpp) and dispatched by extension in matrix_file.cpp.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "quell/io/matrix_file.hpp"

namespace quell::io {

// Lists of strings by variable name: a JSON array of strings (or a single string), a .mat cell
// array of char rows (or a single char row). Signal names live here.
using StringLists = std::map<std::string, std::vector<std::string>>;

// Structs of numeric fields by variable name: a JSON object whose members are numbers or numeric
// arrays, a .mat struct (1×1) whose fields are numeric arrays. MATLAB's InputGroup lives here.
using StructSet = std::map<std::string, MatrixSet>;

struct FileContent {
  MatrixSet matrices;
  StringLists strings;
  StructSet structs;
};

// "FILE" as messages print it.
inline std::string display(const std::filesystem::path& path) { return path.string(); }

// Which format the extension names; throws FileError "FILE: unsupported extension '.x' (expected
// .mat or .json)".
enum class MatrixFormat { mat, json };
MatrixFormat matrix_format(const std::filesystem::path& path);

// Reads by extension.
FileContent read_file_content(const std::filesystem::path& path);

// Writes atomically by the extension of `path`; a struct's fields are written as rows
// (1×k double arrays in .mat, flat arrays in JSON).
void write_file_content(const std::filesystem::path& path,
                        const std::map<std::string, Matrix>& matrices, const StringLists& strings,
                        const StructSet& structs = {});

// The format writers: write to `path` directly (write_file_content wraps them atomically).
FileContent read_json_file(const std::filesystem::path& path);
void write_json_file(const std::filesystem::path& path,
                     const std::map<std::string, Matrix>& matrices, const StringLists& strings,
                     const StructSet& structs);
FileContent read_mat_file(const std::filesystem::path& path);
// zlib for models and matrices; none for long time series, which zlib barely shrinks (the
// mantissas are noise) at many times the cost of writing them.
enum class MatCompression { zlib, none };
void write_mat_file(const std::filesystem::path& path,
                    const std::map<std::string, Matrix>& matrices, const StringLists& strings,
                    const StructSet& structs, MatCompression compression = MatCompression::zlib);

}  // namespace quell::io
