// The scheduled controller in a file (docs/schedule.md "The schedule file"): the grid (variables
// and values) and, at every grid point, the design plant (A, B, C, D) on the aligned modal basis
// and the gains K, L — the matrices the multilinear interpolation uses, so that a reader (quell
// codegen, Python, MATLAB's jsondecode) interpolates the same controller. JSON, every number
// printed to read back as the same double (nlohmann::json's shortest round-trip form).
//
//   write_schedule(c, "arm.schedule.json");
//   const ScheduledController back = read_schedule("arm.schedule.json");   // c to the bit
#pragma once

#include <filesystem>

#include "quell/schedule/scheduled_controller.hpp"

namespace quell {

// Writes atomically (quell/io/atomic_file.hpp). Throws InvalidArgument as check_schedule, and
// FileError as write_text_atomically (a missing directory).
void write_schedule(const ScheduledController& c, const std::filesystem::path& path);

// Throws FileError naming the file and the field: "FILE: cannot open", a JSON syntax error, not a
// schedule file ("format" is not "quell-schedule") or another version, a missing field or one of
// another type, a matrix whose rows are ragged or not of the size the signals ask ("FILE:
// points[3].K is 2x5, expected 2x6"), a non-finite entry, not one point per grid point, a point's
// "values" not its grid point's; the schedule's own checks (check_schedule, the state-space
// model's) re-thrown as FileError "FILE: …".
ScheduledController read_schedule(const std::filesystem::path& path);

}  // namespace quell
