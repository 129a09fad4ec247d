// Whether an MPI launcher started the process: the environment that OpenMPI's mpirun
// (OMPI_COMM_WORLD_SIZE, OpenMPI 4 documentation "mpirun(1)", Environment variables), PMIx
// (PMIX_RANK) and PMI-1/2 launchers such as Slurm's srun (PMI_SIZE) give their ranks.
#include <cstdlib>

#include "quell/sweep/mpi_sweep.hpp"

namespace quell::sweep {

bool started_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

}  // namespace quell::sweep
