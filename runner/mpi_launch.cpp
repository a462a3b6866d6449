#include "runner/mpi_launch.h"

#include <cstdlib>
#include <initializer_list>

namespace crawlerlab {

bool launched_by_mpi_with_peers() {
  // The world size each launcher puts in its ranks' environment: Open MPI, PMI (MPICH, Slurm), PMIx, MPICH's Hydra.
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"})
    if (const char* s = std::getenv(v); s && std::atoi(s) > 1) return true;
  return false;
}

}  // namespace crawlerlab
