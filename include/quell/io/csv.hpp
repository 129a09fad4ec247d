// Time series as CSV: a header row `t,name1,name2,...`, then one row per sample, numbers in
// C locale with full double precision.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "quell/lti/time_series.hpp"

namespace quell {

// LF or CRLF line ends, trailing blank lines ignored, spaces around fields ignored, no quoting.
// One pass over the memory-mapped file (two threads for long files, each on its half of the
// rows), the numbers parsed straight into the series' columns (~30 ns a number).
// Throws FileError naming the file, line and column: "FILE: cannot open (reason)", "FILE: no
// data rows" (empty file or header only), "FILE:1: first column must be 't', got 'x'",
// "FILE:LINE: expected N fields, got M", "FILE:LINE: column 'y': '1.5x' is not a number" (or
// "is not a finite number"), and the TimeSeries checks (t must increase strictly) as
// "FILE: time series: ...". `first_column` names the abscissa the header must start with: t, or
// f for a table over frequency (tfestimate's), held in the series' t.
TimeSeries read_csv(const std::filesystem::path& path, std::string_view first_column = "t");

// Writes atomically, each number in its shortest exact form (the text of std::to_chars: the
// fewest digits that read back to the same double, so read_csv gives back the same doubles). The
// text is formatted and written in chunks of rows, by two threads for long series (~26 ns a
// number).
void write_csv(const std::filesystem::path& path, const TimeSeries& series);

// A table of numbers with a header row (one name per column of `columns`), written atomically
// in the same shortest exact form; throws InvalidArgument if names and columns disagree in number
// or a name holds a comma or line break.
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const Matrix& columns);

}  // namespace quell
