#pragma once
// Crash-safe file replacement: write a sibling temp file, flush it to disk, then rename
// it over the target. A reader sees the old file or the new one, never half of one.

#include <string>
#include <string_view>

#include "core/result.h"

namespace adam::core {

/// Writes `data` to `path` atomically; on failure a diagnostic naming the path and the
/// system error, and the old file is left untouched.
Result<bool> write_file_atomic(const std::string& path, std::string_view data);

/// Whether `filename` (no folder) is a temp file write_file_atomic leaves behind when the
/// process dies before the rename: "NAME.tmp.PID".
bool is_atomic_temp_name(std::string_view filename);

}  // namespace adam::core
