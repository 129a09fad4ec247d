// State-space models in files: .mat (variables A, B, C, D, optional Ts, as MATLAB
// `save sys.mat A B C D` writes them) or .json ({"A": ..., "B": ..., "C": ..., "D": ...,
// "Ts": 0, optional "InputName", "OutputName", "StateName" arrays of strings, optional
// "InputGroup": {"control": [2, 3], "disturbance": [1]} with MATLAB's 1-based input numbers}).
#pragma once

#include <filesystem>

#include "quell/lti/state_space.hpp"

namespace quell {

// A, B, C are required ("FILE: missing variable 'A' (a state-space model needs A, B, C; D and
// Ts are optional)"); D absent or a scalar 0 means zero (as in MATLAB's ss(A, B, C, 0)); Ts
// absent means 0 (continuous). Flat JSON lists (MATLAB's jsonencode of a vector) take the
// shape the other matrices imply: A of one number is 1×1, [] is empty; B of n numbers is n×1
// (one input), of a one-state model 1×m; C of n numbers is 1×n (one output), of a one-state
// model p×1; D is a row when ny = 1, a column when nu = 1. A model without states (A = []) is
// a static gain whose D must have its shape. Optional names: "InputName", "OutputName",
// "StateName" as JSON arrays of strings or .mat cell arrays of char; optional "InputGroup" as a
// JSON object or a .mat struct whose fields are numbers of inputs (1-based; FileError naming
// the group and entry for one outside 1..nu or not an integer). Extra variables are
// ignored. Throws FileError naming the file, the variable and what was expected vs found;
// the model's own checks (sizes, non-finite entries, names) are re-thrown as FileError
// "FILE: state-space model: ...".
StateSpace read_model(const std::filesystem::path& path);

// Writes atomically by extension: .json with the matrices as arrays of rows (a 1×1 one as a
// number), Ts and the names as arrays of strings; .mat (v5, zlib-compressed) with double A, B,
// C, D, Ts and the names as 1×k cell arrays of char; the input groups (when any) as the struct
// InputGroup of 1-based input numbers (1×k double rows in .mat). read_model gives back the same
// model bit for bit (17 significant digits in JSON); a static gain without inputs or outputs loses
// D's other dimension in JSON. Throws FileError (unsupported extension, missing directory).
void write_model(const StateSpace& sys, const std::filesystem::path& path);

}  // namespace quell
