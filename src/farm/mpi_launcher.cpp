#include "farm/mpi_launcher.h"

#include <cstdlib>
#include <initializer_list>

namespace adam::farm {

bool launched_by_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(var)) return true;
  return false;
}

}  // namespace adam::farm
