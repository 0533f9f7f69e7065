#pragma once
// One process at a time in a run folder: `adam evolve` (new or resumed) and `adam report`
// hold a lock on RUN/.lock while they work (fcntl(2), which also tells another process the
// holder's pid). The kernel releases it when the process ends, however it ends, so a lock
// file left by a killed run is taken over at once.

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
