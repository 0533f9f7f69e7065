#pragma once
// Facts about the machine a command runs on, for run records and worker counts.

#include <string>

namespace adam::core {

/// Processors online (at least 1).
int processor_count();

/// Threads this process runs now (from /proc/self/task), 0 when that cannot be read. A
/// fork() is safe only at 1: the child gets the calling thread alone, and a lock another
/// thread held stays held in it forever.
int thread_count();

struct Machine {
  std::string hostname;
  int cpus = 1;
  std::string system;  ///< "Linux 6.1.0-18-amd64 x86_64"
};

Machine this_machine();

/// Now, as ISO 8601 UTC ("2026-12-12T10:20:25Z").
std::string utc_now();

}  // namespace adam::core
