#pragma once
// Crash-safe file replacement: write a sibling temp file, flush it to disk, then rename
// it over the target. A reader sees the old file or the new one, never half of one.

#include <string>
#include <string_view>

namespace adam::core {

/// Writes `data` to `path` atomically. Returns an empty string on success, otherwise a
/// message naming the path and the system error; the old file is then left untouched.
std::string write_file_atomic(const std::string& path, std::string_view data);

/// Whether `filename` (no folder) is a temp file write_file_atomic leaves behind when the
/// process dies before the rename: "NAME.tmp.PID".
bool is_atomic_temp_name(std::string_view filename);

}  // namespace adam::core
