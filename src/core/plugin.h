#pragma once
// Shared libraries beside the executable, opened the first time a command needs them
// (docs/architecture.md, "Loading"). A library's one entry point returns a table of
// functions that starts with its size and the library's core::version(), so that a
// library of another build is refused instead of called.

#include <cstddef>
#include <string>

#include "core/result.h"

namespace adam::core {

/// The folder of the running executable (where its libraries lie); empty if unknown.
std::string executable_directory();

/// A library's entry point, found: the library is open (and stays open).
struct PluginEntry {
  void* function = nullptr;  ///< the entry point, to be called as the table's own type
  std::string path;          ///< the library's file
};

/// Opens `file` beside the executable with dlopen (RTLD_LAZY | `mode`) and finds `entry`;
/// `needed_for` ends the message of a missing library ("to run under MPI").
Result<PluginEntry> find_plugin_entry(const char* file, const char* entry, int mode, const std::string& needed_for);

/// Whether a table of `size` bytes and `version` (null: no table) is of this build, which
/// expects `expected` bytes and core::version().
Result<bool> check_plugin_table(const std::string& path, std::size_t size, std::size_t expected, const char* version);

/// The table of `file`'s `entry`; `Table` starts with its size and the library's version.
/// The entry point is called as a function returning `const Table*`, its declared type.
template <class Table>
Result<const Table*> open_plugin(const char* file, const char* entry, int mode, const std::string& needed_for) {
  auto found = find_plugin_entry(file, entry, mode, needed_for);
  if (!found) return found.diagnostics();
  const Table* table = reinterpret_cast<const Table* (*)()>(found->function)();
  auto ok = check_plugin_table(found->path, table ? table->size : 0, sizeof(Table), table ? table->version : nullptr);
  if (!ok) return ok.diagnostics();
  return table;
}

}  // namespace adam::core
