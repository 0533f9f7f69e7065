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

/// What every table starts with.
struct PluginHeader {
  std::size_t size = 0;           ///< bytes of the whole table
  const char* version = nullptr;  ///< core::version() of the library
};

/// Opens `file` beside the executable with dlopen (RTLD_LAZY | `mode`), calls `entry` and
/// checks the table's size (`table_size`) and version; `needed_for` ends the message of
/// a missing library ("to run under MPI"). The library stays open.
Result<const void*> open_plugin_table(const char* file, const char* entry, int mode, std::size_t table_size,
                                      const std::string& needed_for);

/// The same, typed: `Table` starts with the fields of PluginHeader.
template <class Table>
Result<const Table*> open_plugin(const char* file, const char* entry, int mode, const std::string& needed_for) {
  auto table = open_plugin_table(file, entry, mode, sizeof(Table), needed_for);
  if (!table) return table.diagnostics();
  return static_cast<const Table*>(*table);
}

}  // namespace adam::core
