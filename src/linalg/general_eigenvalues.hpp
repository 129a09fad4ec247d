// Eigenvalues of a general real matrix through LAPACK DGEEV (Parlett–Reinsch balancing,
// Hessenberg reduction, Francis double-shift QR with aggressive early deflation in DHSEQR; Golub
// & Van Loan, Matrix Computations, 4th ed., §7.5). Blocked, unlike Eigen's EigenSolver: 6× faster
// on the 800-state closed loop A − BK of a modal model (0.19 s against 1.1 s). Private to the
// linalg module.
#pragma once

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/types.hpp"

namespace quell::linalg_detail {

// The eigenvalues of the square matrix M, called `name` in messages (complex pairs adjacent,
// positive imaginary part first); throws NumericalError naming `routine` and `name` if the QR
// algorithm does not converge. M must be finite.
inline ComplexVector general_eigenvalues(const char* routine, const char* name, Matrix M) {
  using fortran::fint;
  const fint n = static_cast<fint>(M.rows()), lda = std::max<fint>(1, n), one = 1;
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  double unused = 0.0, optimal = 0.0;
  fint info = 0;
  const char no_vectors = 'N';
  const auto call = [&](double* work, fint lwork) {
    fortran::clear_argument_error();
    dgeev_(&no_vectors, &no_vectors, &n, M.data(), &lda, wr.data(), wi.data(), &unused, &one,
           &unused, &one, work, &lwork, &info, 1, 1);
    info = fortran::check_argument_error("DGEEV", info);
  };
  call(&optimal, -1);  // workspace query
  std::vector<double> work(static_cast<std::size_t>(std::max(optimal, 3.0 * lda)));
  call(work.data(), static_cast<fint>(work.size()));
  require<NumericalError>(info == 0,
                          "{}: the QR algorithm did not converge on the {}x{} matrix {} (DGEEV "
                          "info {})",
                          routine, n, n, name, info);
  ComplexVector eigenvalues(n);
  for (fint k = 0; k < n; ++k) {
    const auto index = static_cast<std::size_t>(k);
    eigenvalues(k) = Complex(wr[index], wi[index]);
  }
  return eigenvalues;
}

}  // namespace quell::linalg_detail
