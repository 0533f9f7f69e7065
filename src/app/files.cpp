#include "app/files.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "core/atomic_file.h"

namespace adam::app {

core::Result<std::string> read_text_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return core::error_at(path, 0, 0, std::string("cannot read file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return core::error_at(path, 0, 0, "cannot read file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::error_at(path, 0, 0, std::string("cannot read file: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return core::error_at(path, 0, 0, "cannot read file: read error");
  return ss.str();
}

core::Result<bool> write_text_file(const std::string& path, const std::string& text) {
  const std::string err = core::write_file_atomic(path, text);
  if (!err.empty()) return core::error_at("", 0, 0, err);
  return true;
}

}  // namespace adam::app
