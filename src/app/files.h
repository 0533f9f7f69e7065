#pragma once
// File access for the commands: every other subsystem takes and returns text.

#include <string>

#include "core/result.h"

namespace adam::app {

/// The whole file, or a diagnostic naming the path and the system error.
core::Result<std::string> read_text_file(const std::string& path);

/// Atomic replacement (temp file + rename); a diagnostic naming the path on failure.
core::Result<bool> write_text_file(const std::string& path, const std::string& text);

}  // namespace adam::app
