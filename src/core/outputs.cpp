#include "core/outputs.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

namespace adam::core {

namespace fs = std::filesystem;

namespace {

core::Diagnostic bad(const std::string& path, const std::string& what) { return core::error_at(path, 0, 0, what); }

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string list(const std::vector<std::string>& extensions) {
  std::string out;
  for (std::size_t i = 0; i < extensions.size(); ++i)
    out += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
  return out;
}

// the nearest folder that exists on the way to `path`
fs::path existing_ancestor(fs::path path) {
  std::error_code ec;
  path = fs::absolute(path, ec);
  while (!path.empty() && !fs::exists(path, ec) && path != path.parent_path()) path = path.parent_path();
  return path;
}

}  // namespace

core::Result<bool> check_outputs(const std::vector<std::string>& inputs, const std::vector<Output>& outputs) {
  std::error_code ec;
  for (const Output& o : outputs) {
    if (o.path.empty()) return bad("", o.option + ": the path is empty");
    for (const auto& in : inputs)
      if (!in.empty() && same_file(o.path, in))
        return bad(o.path, "is an input of this command (" + in + ") and would be overwritten; choose another " + o.option);
    if (o.folder) {
      if (fs::exists(o.path, ec) && !fs::is_directory(o.path, ec))
        return bad(o.path, o.option + ": a file of that name exists, and a folder is needed");
      const fs::path base = existing_ancestor(o.path);
      if (!fs::is_directory(base, ec) || ::access(base.c_str(), W_OK) != 0)
        return bad(o.path, o.option + ": cannot create the folder in " + base.string());
      continue;
    }
    if (fs::is_directory(o.path, ec)) return bad(o.path, o.option + ": is a folder, and a file is needed");
    if (!o.extensions.empty()) {
      const std::string ext = lower(fs::path(o.path).extension().string());
      if (std::find(o.extensions.begin(), o.extensions.end(), ext) == o.extensions.end())
        return bad(o.path, o.option + " must end in " + list(o.extensions));
    }
    fs::path parent = fs::path(o.path).parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec)) return bad(o.path, o.option + ": no such folder " + parent.string());
    if (::access(parent.c_str(), W_OK) != 0) return bad(o.path, o.option + ": cannot write into " + parent.string());
  }
  return true;
}

}  // namespace adam::core
