#pragma once
// User-facing problems as data. A Diagnostic prints as
//   walker.adam:12:7: error: orient 5 outside [0, 3]
// Only `app` decides where they are written.

#include <string>
#include <vector>

namespace adam::core {

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity = Severity::error;
  std::string file;     ///< may be empty (no file, e.g. a config given inline)
  int line = 0;         ///< 1-based; 0 when the problem has no position
  int column = 0;       ///< 1-based byte column; 0 when unknown
  std::string message;  ///< what was expected and what was found, or value and range

  std::string format() const;
};

using Diagnostics = std::vector<Diagnostic>;

Diagnostic error_at(std::string file, int line, int column, std::string message);

bool has_errors(const Diagnostics& diagnostics);

/// All diagnostics, one per line, each ending in '\n'.
std::string format_all(const Diagnostics& diagnostics);

}  // namespace adam::core
