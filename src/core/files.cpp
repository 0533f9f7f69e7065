#include "core/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace adam::core {

namespace {

Diagnostic cannot_read(const std::string& path, const std::string& why) {
  return error_at(display_name(path), 0, 0, "cannot read file: " + why);
}

}  // namespace

std::string display_name(const std::string& path) { return path == kStandardInput ? "<stdin>" : path; }

std::string format_bytes(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

Result<std::string> read_text_file(const std::string& path, std::size_t max_bytes) {
  const bool stdin_input = path == kStandardInput;
  const int fd = stdin_input ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return cannot_read(path, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    if (!stdin_input) ::close(fd);
    return cannot_read(path, "it is a directory");
  }
  std::string text;
  char buffer[65536];
  std::string failure;
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      failure = std::strerror(errno);
      break;
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      failure = "it is larger than the limit of " + format_bytes(max_bytes);
      break;
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  if (!stdin_input) ::close(fd);
  if (!failure.empty()) return cannot_read(path, failure);
  return text;
}

}  // namespace adam::core
