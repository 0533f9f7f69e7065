#include "runs/run_lock.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace adam::runs {

core::Result<RunLock> RunLock::acquire(const std::string& dir) {
  const std::string path = dir + "/" + kLockFile;
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return core::error_at(dir, 0, 0, std::string("cannot lock the run folder: ") + std::strerror(errno));
  // a POSIX record lock: unlike flock's, it is not inherited by the worker processes a
  // run forks, so it ends with the process that took it
  struct flock whole {};
  whole.l_type = F_WRLCK;
  whole.l_whence = SEEK_SET;
  if (::fcntl(fd, F_SETLK, &whole) != 0) {
    const int error = errno;
    struct flock holder {};
    holder.l_type = F_WRLCK;
    holder.l_whence = SEEK_SET;
    const bool known = ::fcntl(fd, F_GETLK, &holder) == 0 && holder.l_type != F_UNLCK;
    ::close(fd);
    if (error != EACCES && error != EAGAIN)
      return core::error_at(dir, 0, 0, std::string("cannot lock the run folder: ") + std::strerror(error));
    return core::error_at(dir, 0, 0,
                          "is in use by another adam process" +
                              (known ? " (pid " + std::to_string(holder.l_pid) + ")" : std::string()) +
                              "; wait for it to end, or stop it, then try again");
  }
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    ::close(fd);
    return core::error_at(dir, 0, 0, std::string("cannot lock the run folder: ") + std::strerror(errno));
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
