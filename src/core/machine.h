#pragma once
// Facts about the machine a command runs on, for run records and worker counts.

#include <string>

namespace adam::core {

/// Processors online (at least 1).
int processor_count();

struct Machine {
  std::string hostname;
  int cpus = 1;
  std::string system;  ///< "Linux 6.1.0-18-amd64 x86_64"
};

Machine this_machine();

/// Now, as ISO 8601 UTC ("2026-12-12T10:20:25Z").
std::string utc_now();

}  // namespace adam::core
