#include "core/plugin.h"

#include <dlfcn.h>

#include <filesystem>
#include <string_view>
#include <system_error>

#include "core/version.h"

namespace adam::core {

namespace fs = std::filesystem;

std::string executable_directory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

Result<PluginEntry> find_plugin_entry(const char* file, const char* entry, int mode, const std::string& needed_for) {
  const std::string dir = executable_directory();
  if (dir.empty())
    return error_at(file, 0, 0, "cannot find the folder of the running program (/proc/self/exe), where " +
                                    std::string(file) + " must lie");
  const std::string path = (fs::path(dir) / file).string();
  const std::string beside = "; adam needs " + std::string(file) + " beside it " + needed_for +
                             " (it is built with adam, into the same folder)";
  void* handle = ::dlopen(path.c_str(), RTLD_LAZY | mode);
  if (!handle) {
    // dlerror starts with the path, which the diagnostic names already
    std::string why = ::dlerror();
    if (why.starts_with(path + ": ")) why.erase(0, path.size() + 2);
    return error_at(path, 0, 0, "cannot load the library: " + why + beside);
  }
  void* symbol = ::dlsym(handle, entry);
  if (!symbol) return error_at(path, 0, 0, "not a library of adam: it has no function " + std::string(entry));
  return PluginEntry{symbol, path};
}

Result<bool> check_plugin_table(const std::string& path, std::size_t size, std::size_t expected, const char* version) {
  const std::string_view v = version ? version : "";
  if (size != expected || v != core::version())
    return error_at(path, 0, 0, "is from another build of adam (version '" + std::string(v) + "'; this adam is " +
                                    core::version() + "): rebuild adam");
  return true;
}

}  // namespace adam::core
