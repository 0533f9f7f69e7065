#pragma once
// Reading the files the commands are given; writing goes through write_file_atomic.

#include <string>

#include "core/result.h"

namespace adam::core {

/// The whole file, or a diagnostic naming the path and the system error.
Result<std::string> read_text_file(const std::string& path);

}  // namespace adam::core
