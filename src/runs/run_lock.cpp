#include "runs/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace adam::runs {

core::Result<RunLock> RunLock::acquire(const std::string& dir) {
  const std::string path = dir + "/" + kLockFile;
  const auto failed = [&](int error) {
    return core::error_at(dir, 0, 0, std::string("cannot lock the run folder: ") + std::strerror(error));
  };
  // read-only: a file open for writing would keep its file system from being remounted
  // read-only, and an evolution must meet a read-only disk like any other writer
  const int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return failed(errno);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char pid[32] = "";
    const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
    ::close(fd);
    if (error != EWOULDBLOCK) return failed(error);
    std::string holder = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "";
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    return core::error_at(dir, 0, 0,
                          "is in use by another adam process" + (holder.empty() ? "" : " (pid " + holder + ")") +
                              "; wait for it to end, or stop it, then try again");
  }
  // the holder's pid, for the message another process gives
  const std::string me = std::to_string(::getpid()) + "\n";
  const int out = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  const bool written = out >= 0 && ::write(out, me.data(), me.size()) == static_cast<ssize_t>(me.size());
  if (out >= 0) ::close(out);
  if (!written) {
    const int error = errno;
    ::close(fd);
    return failed(error);
  }
  return RunLock(fd, path);
}

RunLock::RunLock(RunLock&& other) noexcept : m_fd(other.m_fd), m_path(std::move(other.m_path)) { other.m_fd = -1; }

RunLock::~RunLock() {
  if (m_fd < 0) return;
  ::unlink(m_path.c_str());  // while still held, so nobody else's lock is removed
  ::close(m_fd);
}

}  // namespace adam::runs
