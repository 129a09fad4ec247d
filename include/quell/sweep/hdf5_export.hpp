// A sweep's records as one HDF5 file (docs/sweep-store.md "HDF5 export", `quell sweep export
// --hdf5`): the rows in the order of the CSV export (quell/sweep/csv_export.hpp), one dataset per
// column — /point (int64), /swept/PATH, /scalars/NAME (float64, NaN where the CSV field is
// empty), /arrays/NAME (float64, points × the longest array, NaN beyond a point's length),
// /tracked_kinds (UTF-8 strings, points × the most tracked modes, "" beyond a point's), /error
// (UTF-8 strings, "" where the study ran) — and the store's identity as attributes of the
// root group (format, case_file, case_hash, grid, shard; points: of the whole grid).
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "quell/sweep/point_record.hpp"
#include "quell/sweep/result_store.hpp"

namespace quell::sweep {

// The format of the export, its root attribute `format`.
inline constexpr std::string_view kHdf5ExportFormat = "quell sweep hdf5 1";

// Writes the file atomically. Throws InvalidArgument when a record has another number of swept
// values than identity.variables, FileError as quell::write_hdf5.
void write_hdf5_export(const std::filesystem::path& path, const StoreIdentity& identity,
                       std::vector<PointRecord> records);

}  // namespace quell::sweep
