// Whether an MPI launcher started this process: asked of the environment alone, so that a build
// without MPI still knows it was started by mpirun or srun (and can say so) and a build with it
// calls MPI_Init only when there are peers to talk to.
#pragma once

namespace crawlerlab {

// True when an MPI launcher (mpirun, srun) started this process among several.
bool launched_by_mpi_with_peers();

}  // namespace crawlerlab
