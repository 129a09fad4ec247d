// 2-D arrays of doubles in NumPy's .npy format (numpy.lib.format; NEP 1, "A Simple File Format
// for NumPy Arrays"): what numpy.save writes for a float64 matrix and numpy.load reads back.
#pragma once

#include <filesystem>

#include "quell/linalg/types.hpp"

namespace quell {

// Reads a 2-D array of little-endian float64 ('<f8'), C or Fortran order, format version 1.0,
// 2.0 or 3.0, as a rows × columns Matrix. The header is parsed strictly: a dict with exactly
// the keys 'descr', 'fortran_order' and 'shape', and the data must be exactly the shape's size.
// Sizes are checked against the file's size before anything is allocated. Throws FileError
// naming the file and the field: "FILE: cannot open (reason)", "FILE: not a .npy file (...)",
// "FILE: .npy version M.m is not supported (...)", "FILE: truncated .npy file: ...", "FILE:
// .npy header: 'descr' is '<f4', expected '<f8' (...)", "FILE: .npy header: 'shape' is (3,),
// expected 2 dimensions (rows, columns)", "FILE: .npy data: 'shape' (R, C) needs B bytes, the
// file holds A after the header", and the header's syntax errors.
Matrix read_npy(const std::filesystem::path& path);

// Writes `M` atomically as format version 1.0, '<f8', Fortran order (column-major, as a Matrix
// is stored, so the data is written as it is); numpy.load gives back the same array. Throws
// FileError as write_atomically does.
void write_npy(const std::filesystem::path& path, const Matrix& M);

}  // namespace quell
