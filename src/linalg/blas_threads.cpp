// OpenBLAS's thread count (OpenBLAS FAQ: openblas_set_num_threads, which takes effect at once,
// unlike OPENBLAS_NUM_THREADS, read when the library is loaded; openblas_get_num_threads).
#include "quell/linalg/blas_threads.hpp"

#include "fortran.hpp"
#include "quell/base/error.hpp"

namespace quell {

bool set_blas_threads(int threads) {
  require(threads >= 1, "set_blas_threads: threads must be >= 1, got {}", threads);
  if (&openblas_set_num_threads == nullptr) return false;
  openblas_set_num_threads(threads);
  return true;
}

int blas_threads() { return &openblas_get_num_threads == nullptr ? 0 : openblas_get_num_threads(); }

}  // namespace quell
