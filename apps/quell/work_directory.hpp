// The temporary directory a command writes its output directory in (`quell run`, `quell sweep
// report`): a sibling of OUT named ".OUT.tmp-PID-RANDOM", moved into place with
// quell::replace_directory when complete, so OUT never holds a half-written output; those that a
// killed process left are removed by the next command into the same OUT.
#pragma once

#include <filesystem>
#include <functional>

namespace quell::cli {

// Writes the directory `out` whole: `fill` writes into a fresh sibling directory of `out` (its
// argument), which then replaces `out` (quell::replace_directory); FileError when `out` exists and
// is not a directory, its parent does not exist or the directory cannot be created; an exception
// from `fill` or SIGINT/SIGTERM/SIGHUP (InterruptCleanup) removes the work directory and leaves
// `out` as it was, and the exception propagates.
void write_directory(const std::filesystem::path& out,
                     const std::function<void(const std::filesystem::path&)>& fill);

}  // namespace quell::cli
