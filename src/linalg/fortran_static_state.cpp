// The one mutex of the Fortran routines with static state (fortran_static_state.hpp).
#include "fortran_static_state.hpp"

namespace quell::fortran {

std::unique_lock<std::mutex> lock_static_state() {
  static std::mutex mutex;
  return std::unique_lock(mutex);
}

}  // namespace quell::fortran
