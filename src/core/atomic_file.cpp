#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/interrupt.h"

namespace adam::core {

namespace {
constexpr std::string_view kTempMark = ".tmp.";

Diagnostic failure(const std::string& what, const std::string& path) {
  return error_at("", 0, 0, what + " '" + path + "': " + std::strerror(errno));
}

std::string parent_dir(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}
}  // namespace

Result<bool> write_file_atomic(const std::string& path, std::string_view data) {
  const std::string tmp = path + std::string(kTempMark) + std::to_string(::getpid());
  const TempFileMark mark(tmp);  // removed by a second Ctrl-C too
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return failure("cannot write", path);
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      Diagnostic msg = failure("cannot write", path);
      ::close(fd);
      ::unlink(tmp.c_str());
      return msg;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  const bool closed = ::close(fd) == 0;
  if (!synced || !closed) {
    Diagnostic msg = failure("cannot write", path);
    ::unlink(tmp.c_str());
    return msg;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    Diagnostic msg = failure("cannot replace", path);
    ::unlink(tmp.c_str());
    return msg;
  }
  // make the rename itself durable
  const int dir = ::open(parent_dir(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return true;
}

bool is_atomic_temp_name(std::string_view filename) {
  const auto mark = filename.rfind(kTempMark);
  if (mark == std::string_view::npos || mark == 0) return false;
  const auto pid = filename.substr(mark + kTempMark.size());
  return !pid.empty() && pid.find_first_not_of("0123456789") == std::string_view::npos;
}

}  // namespace adam::core
