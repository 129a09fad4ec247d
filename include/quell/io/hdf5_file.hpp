// Tables of numbers and text as an HDF5 file (the HDF5 C API, Debian libhdf5-dev): named
// datasets of doubles (of any dimensions, row-major), 64-bit integers and UTF-8
// strings (variable length), and text or integer attributes of the root group, readable by h5py
// (`h5py.File(path)["scalars/gamma"][:]`) and MATLAB (`h5read(path, "/scalars/gamma")`; MATLAB
// shows a rows × columns dataset transposed, as columns × rows).
//
// Thread-safe: Debian's HDF5 is built thread-safe (its API takes a global lock,
// docs/architecture.md "Threads"), and each call has its own file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace quell {

struct Hdf5Doubles {
  std::string path;  // inside the file, "/scalars/gamma": the groups are created as needed
  std::vector<double> values;
  // the dataset's dimensions, whose product is values.size() (row-major: {rows, columns}); empty:
  // 1-D of values.size()
  std::vector<std::size_t> dims;
};

struct Hdf5Integers {
  std::string path;
  std::vector<std::int64_t> values;  // a 1-D dataset
};

struct Hdf5Strings {
  std::string path;
  std::vector<std::string> values;  // variable-length UTF-8 strings
  std::vector<std::size_t> dims;    // as Hdf5Doubles::dims
};

struct Hdf5Contents {
  std::vector<std::pair<std::string, std::string>> text_attributes;      // of the root group
  std::vector<std::pair<std::string, std::int64_t>> integer_attributes;  // of the root group
  std::vector<Hdf5Doubles> doubles;
  std::vector<Hdf5Integers> integers;
  std::vector<Hdf5Strings> strings;
};

// Writes `contents` to `path` atomically (quell/io/atomic_file.hpp: the file appears complete or
// not at all). Throws InvalidArgument when a dataset's values are not the product of its dims or
// two datasets have one path; FileError "PATH: cannot write the HDF5 file (…)" when HDF5 fails.
void write_hdf5(const std::filesystem::path& path, const Hdf5Contents& contents);

}  // namespace quell
