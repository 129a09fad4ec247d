// Private to the io module: the .npy format's header and data column by column, so that a time
// series (t and its values, two arrays) is read and written without a copy into one matrix.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "quell/linalg/types.hpp"

namespace quell::io {

// What a checked header says: the shape, the order and where the data starts. The data is
// known to be exactly rows × cols doubles long.
struct NpyLayout {
  Eigen::Index rows = 0;
  Eigen::Index cols = 0;
  bool fortran_order = false;
  std::uint64_t data_offset = 0;
};

// An open .npy file: the stream positioned at the data, and its layout. Throws FileError as
// read_npy documents.
struct NpyReader {
  std::ifstream in;
  NpyLayout layout;
};
NpyReader open_npy(const std::filesystem::path& path);

// Reads the data column by column: column j into columns[j] (layout.rows contiguous doubles;
// columns.size() == layout.cols). Throws FileError "FILE: read error" on a short read.
void read_npy_columns(NpyReader& reader, const std::filesystem::path& path,
                      const std::vector<double*>& columns);

// Writes a Fortran-order '<f8' array to `path` (not atomically; callers wrap it in
// write_atomically) whose columns are those of `blocks`, side by side (each `rows` tall).
// Throws FileError if the file cannot be created or written.
void write_npy_columns(const std::filesystem::path& path, Eigen::Index rows,
                       const std::vector<Eigen::Map<const Matrix>>& blocks);

}  // namespace quell::io
