#pragma once
// One process at a time in a run folder: `adam evolve` (new or resumed) and `adam report`
// hold RUN/.lock with flock(2) while they work, and the file names the holder's pid. The
// kernel releases the lock when the process ends, however it ends, so a lock file left by
// a killed run is taken over at once. (Worker processes close their copy of it.)

#include <string>

#include "core/result.h"

namespace adam::runs {

inline constexpr const char* kLockFile = ".lock";

class RunLock {
 public:
  /// The lock of `dir` (which must exist), or an error naming the pid that holds it.
  static core::Result<RunLock> acquire(const std::string& dir);

  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();  ///< removes the lock file and releases the lock

 private:
  RunLock(int fd, std::string path) : m_fd(fd), m_path(std::move(path)) {}
  int m_fd = -1;
  std::string m_path;
};

}  // namespace adam::runs
