#include "app/plugins.h"

#include <dlfcn.h>

#include <filesystem>
#include <string_view>
#include <system_error>

#include "core/interrupt.h"
#include "core/version.h"

namespace adam::app {

namespace fs = std::filesystem;

std::string executable_directory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

namespace {

// opens `file` beside the executable and checks that its table is of this build: the
// same version and the same layout. `mode` adds to RTLD_LAZY (symbols bound on first
// call, as for the libraries an executable names).
template <class Table>
core::Result<const Table*> open_plugin(const char* file, const char* entry, int mode, const std::string& needed_for) {
  const std::string dir = executable_directory();
  if (dir.empty())
    return core::error_at(file, 0, 0, "cannot find the folder of the running program (/proc/self/exe), where " +
                                          std::string(file) + " must lie");
  const std::string path = (fs::path(dir) / file).string();
  const std::string beside = "; adam needs " + std::string(file) + " beside it " + needed_for +
                             " (it is built with adam, into the same folder)";
  void* handle = ::dlopen(path.c_str(), RTLD_LAZY | mode);
  if (!handle) {
    // dlerror starts with the path, which the diagnostic names already
    std::string why = ::dlerror();
    if (why.starts_with(path + ": ")) why.erase(0, path.size() + 2);
    return core::error_at(path, 0, 0, "cannot load the library: " + why + beside);
  }
  void* symbol = ::dlsym(handle, entry);
  if (!symbol) return core::error_at(path, 0, 0, "not a library of adam: it has no function " + std::string(entry));
  const Table* table = reinterpret_cast<const Table* (*)()>(symbol)();
  const std::string_view version = table && table->version ? table->version : "";
  if (!table || table->size != sizeof(Table) || version != core::version())
    return core::error_at(path, 0, 0, "is from another build of adam (version '" + std::string(version) +
                                          "'; this adam is " + core::version() + "): rebuild adam");
  return table;
}

}  // namespace

core::Result<const MediaPlugin*> media_plugin() {
  static const auto opened = [] {
    auto table =
        open_plugin<MediaPlugin>(kMediaPluginFile, kMediaPluginEntry, RTLD_LOCAL, "to draw, film and write reports");
    // one interrupt flag and one temp-file registry for adam and the library (core/interrupt.h)
    if (table) (*table)->use_interrupt_state(core::interrupt_state());
    return table;
  }();
  return opened;
}

core::Result<const farm::MpiPlugin*> mpi_plugin() {
  // Open MPI opens its own components, which look for its symbols in the global scope
  static const auto opened =
      open_plugin<farm::MpiPlugin>(farm::kMpiPluginFile, farm::kMpiPluginEntry, RTLD_GLOBAL, "to run under MPI");
  return opened;
}

}  // namespace adam::app
