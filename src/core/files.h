#pragma once
// Reading the files the commands are given; writing goes through write_file_atomic. Every
// read has a size limit and stops as soon as the file passes it, so an endless input
// (/dev/zero, a pipe that never closes its end) is refused rather than read for ever.

#include <cstddef>
#include <string>

#include "core/result.h"

namespace adam::core {

/// The path that stands for standard input.
inline constexpr const char* kStandardInput = "-";

/// How `path` is named in messages: "<stdin>" for standard input.
std::string display_name(const std::string& path);

/// The whole file (standard input for "-"), or a diagnostic naming the path and the system
/// error, or saying that the file is larger than `max_bytes`.
Result<std::string> read_text_file(const std::string& path, std::size_t max_bytes);

/// "16 MiB", "512 KiB", "100 bytes"
std::string format_bytes(std::size_t bytes);

}  // namespace adam::core
