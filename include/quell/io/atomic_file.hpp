// Writing files so that a reader never sees a partial one: the content goes to a temporary file
// beside the target, which replaces the target only once it is complete.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace quell {

// Calls write(temporary_path), fsyncs the file, then renames it onto `target`. The temporary
// file is in the target's directory (same file system, so the rename is atomic) and named
// ".NAME.tmp-PID-RANDOM"; `write` must create it. If write throws, the temporary file is
// removed, `target` is left as it was, and the exception propagates.
// Throws FileError "TARGET: cannot write: directory 'DIR' does not exist" (before calling
// write), or when write created no file or the rename fails (the temporary is removed).
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

// `text` written to `target` that way; FileError "TARGET: cannot write" when the stream fails.
void write_text_atomically(const std::filesystem::path& target, std::string_view text);

// Moves the complete directory `staged` to `target` (same file system) in one step: renamed
// when `target` does not exist, else the two swapped atomically (a reader, or a crash, finds the
// earlier or the new directory whole, never neither) and the earlier one, then at `staged`,
// removed. Throws FileError "TARGET: ..." when `target` is not a directory or the rename fails
// (`staged` and `target` are then as they were).
void replace_directory(const std::filesystem::path& staged, const std::filesystem::path& target);

}  // namespace quell
