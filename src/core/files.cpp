#include "core/files.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace adam::core {

Result<std::string> read_text_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return error_at(path, 0, 0, std::string("cannot read file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return error_at(path, 0, 0, "cannot read file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return error_at(path, 0, 0, std::string("cannot read file: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return error_at(path, 0, 0, "cannot read file: read error");
  return ss.str();
}

}  // namespace adam::core
