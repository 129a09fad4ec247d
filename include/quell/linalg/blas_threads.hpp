// The threads of the BLAS itself (OpenBLAS's pool, beside any threads of the caller;
// docs/architecture.md, Threads). A sweep on a thread pool or on MPI ranks runs the BLAS on one
// thread: the pool is the parallelism, and OpenBLAS's results depend on its thread count in the
// last bits (its threaded kernels split sums), so one count gives the same records however the
// sweep runs.
#pragma once

namespace quell {

// Sets OpenBLAS's thread count for the whole process (openblas_set_num_threads) and returns
// true; returns false, changing nothing, when the BLAS linked is not OpenBLAS. A process-wide
// setting: for programs (the quell CLI), not for a library call. Throws InvalidArgument for
// threads < 1.
bool set_blas_threads(int threads);

// OpenBLAS's thread count now (openblas_get_num_threads); 0 when the BLAS linked is not OpenBLAS.
// With set_blas_threads, a caller that needs one count for a while (a sweep run from Python) can
// give the process its own count back afterwards.
int blas_threads();

}  // namespace quell
