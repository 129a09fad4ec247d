// The HDF5 export of a sweep's records: the columns of the CSV export as datasets
// (docs/sweep-store.md "HDF5 export"), written with quell::write_hdf5.
#include "quell/sweep/hdf5_export.hpp"

#include <algorithm>
#include <limits>

#include "quell/base/error.hpp"
#include "quell/io/hdf5_file.hpp"
#include "quell/sweep/csv_export.hpp"

namespace quell::sweep {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

Hdf5Contents identity_attributes(const StoreIdentity& identity) {
  return {.text_attributes = {{"format", std::string(kHdf5ExportFormat)},
                              {"case_file", identity.case_file},
                              {"case_hash", identity.case_hash},
                              {"grid", identity.grid},
                              {"shard", identity.shard}},
          .integer_attributes = {{"points", identity.points}}};
}

}  // namespace

void write_hdf5_export(const std::filesystem::path& path, const StoreIdentity& identity,
                       std::vector<PointRecord> records) {
  for (const PointRecord& r : records)
    require(r.swept.size() == identity.variables.size(),
            "point {}: {} swept values for {} variables", r.point, r.swept.size(),
            identity.variables.size());
  std::sort(records.begin(), records.end(), exported_before);
  Hdf5Contents c = identity_attributes(identity);
  Hdf5Integers points{.path = "/point"};
  Hdf5Strings errors{.path = "/error"};
  for (const PointRecord& r : records) {
    points.values.push_back(r.point);
    errors.values.push_back(r.error);
  }
  c.integers.push_back(std::move(points));
  c.strings.push_back(std::move(errors));
  for (std::size_t j = 0; j < identity.variables.size(); ++j) {
    Hdf5Doubles swept{.path = "/swept/" + identity.variables[j]};
    for (const PointRecord& r : records) swept.values.push_back(r.swept[j]);
    c.doubles.push_back(std::move(swept));
  }
  for (std::size_t s = 0; s < kScalarColumns.size(); ++s) {
    Hdf5Doubles scalar{.path = "/scalars/" + std::string(kScalarColumns[s])};
    for (const PointRecord& r : records) scalar.values.push_back(r.scalars[s].value_or(kNone));
    c.doubles.push_back(std::move(scalar));
  }
  for (std::size_t a = 0; a < kArrayColumns.size(); ++a) {
    std::size_t length = 0;
    for (const PointRecord& r : records) length = std::max(length, r.arrays[a].size());
    Hdf5Doubles array{.path = "/arrays/" + std::string(kArrayColumns[a])};
    for (const PointRecord& r : records) {
      array.values.insert(array.values.end(), r.arrays[a].begin(), r.arrays[a].end());
      array.values.resize(array.values.size() + length - r.arrays[a].size(), kNone);
    }
    array.dims = {records.size(), length};  // points × 0 when no point has the array
    c.doubles.push_back(std::move(array));
  }
  std::size_t kinds = 0;
  for (const PointRecord& r : records) kinds = std::max(kinds, r.tracked_kinds.size());
  Hdf5Strings tracked_kinds{.path = "/tracked_kinds", .dims = {records.size(), kinds}};
  for (const PointRecord& r : records) {
    tracked_kinds.values.insert(tracked_kinds.values.end(), r.tracked_kinds.begin(),
                                r.tracked_kinds.end());
    tracked_kinds.values.resize(tracked_kinds.values.size() + kinds - r.tracked_kinds.size());
  }
  c.strings.push_back(std::move(tracked_kinds));
  write_hdf5(path, c);
}

}  // namespace quell::sweep
