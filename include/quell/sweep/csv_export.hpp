// A sweep's records as one CSV table (docs/sweep.md, `quell sweep export --csv`): one row per
// point, sorted by the swept values (the first variable first; then by point), columns: the
// swept paths, the scalars of kScalarColumns, each array as NAME[1] … NAME[n] (n the longest
// over the points; empty beyond a point's length), the tracked modes' kinds as
// tracked_kinds[1] … (text), then `error`. Numbers in the shortest form
// that reads back as the same double (std::to_chars; inf and -inf as such), empty for none; the
// error quoted as RFC 4180 says. The text depends only on the records' values, so every way of
// running a sweep (threads, shards, MPI ranks) exports the same bytes.
#pragma once

#include <string>
#include <vector>

#include "quell/sweep/point_record.hpp"

namespace quell::sweep {

// The order of the export's rows: a before b by their swept values (lexicographic, the first
// variable first), then by point.
bool exported_before(const PointRecord& a, const PointRecord& b);

// `variables` the swept paths (the records' swept values, in order). Throws InvalidArgument
// when a record has another number of swept values.
std::string csv_table(const std::vector<std::string>& variables, std::vector<PointRecord> records);

}  // namespace quell::sweep
