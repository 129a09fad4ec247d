// The MPI interface of the sweep module without MPI: linked by the `quell` executable (which
// replaces itself with `quell-mpi` under an MPI launcher, src/sweep/CMakeLists.txt) and by every
// executable of a build where CMake found no MPI. A sweep started by an MPI launcher is then
// refused with this message (each rank would otherwise run the whole grid into one store), and
// --shard is the way to split a sweep.
#include <cstdlib>

#include "quell/base/error.hpp"
#include "quell/sweep/mpi_sweep.hpp"

namespace quell::sweep {
namespace {

[[noreturn]] void without_mpi() {
  throw InvalidArgument(
      "quell was built without MPI (CMake found no MPI library): run the sweep without mpirun, "
      "or split it with --shard i/N and quell sweep merge");
}

}  // namespace

bool mpi_available() { return false; }

MpiSession::MpiSession() { without_mpi(); }
MpiSession::~MpiSession() = default;
void MpiSession::abort(int code) const { std::_Exit(code); }
void MpiSession::barrier() const {}

std::string mpi_agreement(const MpiSession&, const RankSetup&) { without_mpi(); }

void run_sweep_mpi(const MpiSession&, const SweepCase&, const SweepGrid&,
                   const std::vector<std::int64_t>&, const SweepOptions&,
                   const std::function<void(PointRecord)>&,
                   const std::function<void(const SweepProgress&)>&) {
  without_mpi();
}

}  // namespace quell::sweep
