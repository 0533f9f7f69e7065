#pragma once
// Whether adam runs under MPI, told from the environment alone: `adam evolve` asks it
// before it opens libadam_mpi.so, so this part links no MPI.

namespace adam::farm {

/// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun).
bool launched_by_mpi();

}  // namespace adam::farm
