// A sweep distributed over MPI ranks (docs/sweep.md, `mpirun -n N quell sweep …`): rank 0 is the
// dispatcher and the only writer, ranks 1 … N−1 are workers that ask for a point, run it and
// send its record back with the next request (dynamic self-scheduling: a slow point holds up
// only its rank). Implemented by one of two archives an executable links
// (src/sweep/CMakeLists.txt): quell_sweep_mpi on OpenMPI (mpi_available()), or
// quell_sweep_without_mpi, where every function here but the first two throws InvalidArgument
// "quell was built without MPI".
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "quell/sweep/run_sweep.hpp"

namespace quell::sweep {

// Whether this build has MPI.
bool mpi_available();

// Whether the process was started by an MPI launcher (mpirun/mpiexec of OpenMPI, or a PMI
// launcher such as Slurm's srun: OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE in the environment).
bool started_by_mpi_launcher();

// MPI for the life of the object: MPI_Init_thread (MPI_THREAD_FUNNELED: only the thread that
// made it calls MPI) and MPI_Finalize. One per process; not copyable. Throws InvalidArgument
// without MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank (MPI_Abort) with exit status `code`: for a failure of rank 0 while the
  // workers wait for it.
  [[noreturn]] void abort(int code) const;
  // Returns once every rank has called it (MPI_Barrier).
  void barrier() const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

// What one rank set up: its failure ("" for none), and what the ranks must agree on.
struct RankSetup {
  std::string error;      // the message of what this rank's setup threw, "" when it succeeded
  std::string case_file;  // as given
  std::string case_hash;  // case_hash of its text
  std::string grid;       // SweepGrid::description
};

// Collective (every rank calls it): "" when every rank set up and all agree with rank 0, else one
// message, the same on every rank: rank 0's error, or "rank K: ERROR" for the first other rank
// that failed, or "the MPI ranks disagree on the case file: rank K has FILE with hash H, rank 0
// FILE0 with hash H0" (or "on the grid: …").
std::string mpi_agreement(const MpiSession& mpi, const RankSetup& setup);

// Collective. Rank 0 hands out `points` (its list; the workers' is ignored) one at a time and
// receives the records, calling on_point and progress as run_sweep does; ranks > 0 run the points
// they are sent (run_point) until told to stop. With one rank, rank 0 runs the points itself on
// `options.threads` threads (run_sweep). Throws as run_sweep; an MPI failure ends every rank
// (MPI_ERRORS_ARE_FATAL, the default handler). The records cross as native bytes: the ranks
// run on machines of one architecture.
void run_sweep_mpi(const MpiSession& mpi, const SweepCase& sweep_case, const SweepGrid& grid,
                   const std::vector<std::int64_t>& points, const SweepOptions& options,
                   const std::function<void(PointRecord)>& on_point,
                   const std::function<void(const SweepProgress&)>& progress = {});

}  // namespace quell::sweep
