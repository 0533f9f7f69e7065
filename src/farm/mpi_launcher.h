#pragma once
// MPI as adam sees it before it links any: whether an MPI launcher started this process,
// told from the environment alone, and libadam_mpi.so, opened on first use.

#include "core/result.h"
#include "farm/mpi_plugin.h"

namespace adam::farm {

/// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun).
bool launched_by_mpi();

/// libadam_mpi.so's table (opened once per process, never closed); on failure an error
/// naming the file and why.
core::Result<const MpiPlugin*> mpi_plugin();

}  // namespace adam::farm
