#include "farm/mpi_launcher.h"

#include <dlfcn.h>

#include <cstdlib>
#include <initializer_list>

#include "core/plugin.h"

namespace adam::farm {

bool launched_by_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(var)) return true;
  return false;
}

core::Result<const MpiPlugin*> mpi_plugin() {
  // Open MPI opens its own components, which look for its symbols in the global scope
  static const auto opened = core::open_plugin<MpiPlugin>(kMpiPluginFile, kMpiPluginEntry, RTLD_GLOBAL, "to run under MPI");
  return opened;
}

}  // namespace adam::farm
