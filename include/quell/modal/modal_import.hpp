// Importing an external FEA's mass-normalized modes into a ModalModel: a modal table in CSV (the
// tables of thesis Appendix J) and the .dat output of a CalculiX *FREQUENCY step. The result is
// the same kind of ModalModel that modal_model(ModalSolution, ...) gives from quell's own FE, so
// a modal state-space model can be built from either. Formats: docs/modal-import.md.
//
//   const ModalModel thesis = read_modal_table("examples/cantilever/cantilever_modes.csv",
//       {.dofs = {parse_dof_source("tip:uy=tip_disp"), parse_dof_source("actuator:rz=rot_L6")}});
//   const ModalModel ccx = read_calculix_dat("cantilever.dat",
//       {.dofs = {parse_dof_source("tip:uy=node 201 dof 2")}});
//   const ModalModel m = modal_model(ccx, {"tip:uy"}, 6);  // the names and modes quell uses
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "quell/modal/modal_model.hpp"

namespace quell {

// One DOF of an imported model: its name in the ModalModel and where its values are in the file.
struct DofSource {
  std::string name;    // e.g. "tip:uy"
  std::string source;  // CSV: a column name; CalculiX: "node N dof D", D = 1, 2, 3 (ux, uy, uz)
};

// Parses "NAME=SOURCE" (spaces around both trimmed) or "NAME" (the source is the name itself).
// Throws InvalidArgument "DOF 'TEXT': expected NAME or NAME=SOURCE, got an empty name/source".
DofSource parse_dof_source(std::string_view text);

struct ModalTableOptions {
  // The DOF columns, in this order. Empty: every column except `mode`, the frequency column and
  // the `ignore` columns, in file order, named by their column names.
  std::vector<DofSource> dofs;
  // Columns that are neither DOFs nor used (default: the thesis transcription's printed A-matrix
  // entries, which may be empty); only consulted when `dofs` is empty.
  std::vector<std::string> ignore = {"w2_printed", "damp_printed"};
  // Participation factors for base excitation: base direction (ux, uy, uz) → the column that
  // holds Γ_d of each mode, e.g. {{"uy", "gamma_uy"}}. These columns are never DOFs.
  std::map<std::string, std::string> participation;
};

// Reads a modal table: a header row, then one row per mode. Columns (any order, names trimmed):
//   mode         optional; if present, the rows must be numbered 1, 2, 3, ...
//   omega_rad_s  natural frequency ω [rad/s], or instead
//   f_hz         natural frequency f [Hz] (ω = 2πf); exactly one of the two
//   others       mass-normalized mode rows at DOFs (selected by `options`)
// Frequencies must be finite, ≥ 0 and ascending; ω = 0 marks a rigid-body mode. LF or CRLF line
// ends, trailing blank lines ignored, no quoting. Throws FileError "FILE:LINE: ..." naming the
// column and the expected and found values: cannot open, no data rows, no or two frequency
// columns, unknown or duplicate column, ragged row, non-numeric or non-finite field, mode
// numbers out of sequence, negative or descending frequencies, a bad participation direction.
ModalModel read_modal_table(const std::filesystem::path& path,
                            const ModalTableOptions& options = {});

struct CalculixOptions {
  // The DOFs to import ("node N dof D"), in this order; must not be empty. CalculiX expands beam
  // and shell elements to solids; `node` is the user's beam node (CalculiX prints its
  // displacement as the mean over the expanded section). Rotations are not in the .dat output.
  std::vector<DofSource> dofs;
  // Frequencies below this [rad/s] are rigid-body modes and set to exactly 0 (CalculiX returns
  // them as rounding noise, with eigenvalues of either sign). 0: only exact zeros are rigid.
  double rigid_tolerance = 0.0;
};

// Reads the eigenvalues and the displacements (`*NODE PRINT ... U`) at the selected nodes of the
// first *FREQUENCY step in a CalculiX .dat file. CalculiX normalizes the eigenvectors to unit
// modal mass (the .frd of the same run prints the generalized mass "PGM 1.0" for each mode), so
// the rows are mass-normalized. ω = √eigenvalue. Throws FileError naming the file (and line):
// cannot open, no eigenvalue output (no *FREQUENCY step), malformed lines, a negative eigenvalue
// beyond rigid_tolerance², a selected node not printed for some mode; InvalidArgument for an
// empty `dofs` or a source that is not "node N dof D" with N ≥ 1 and D in 1..3.
ModalModel read_calculix_dat(const std::filesystem::path& path, const CalculixOptions& options);

// The rows of `imported` at `dof_names` (in that order; each must be one of imported.dofs()) for
// its lowest `modes` modes (0: all; at most imported.modes()), with the participation factors of
// those modes: the same names and ordering as modal_model(solution, fe.dofs, dof_names) of
// quell's own FE. Throws InvalidArgument for an
// unknown DOF (naming the valid ones) or too many modes.
ModalModel modal_model(const ModalModel& imported, const std::vector<std::string>& dof_names,
                       Eigen::Index modes = 0);

}  // namespace quell
