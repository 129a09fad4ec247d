// The D/G-scaling upper bound on μ by SLICOT AB13MD (Fan, Tits & Doyle, IEEE TAC 36, 1991): full
// complex blocks (type 2) and real scalars (type 1, size 1).
#include "quell/linalg/structured_singular_value.hpp"

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "quell/base/error.hpp"

namespace quell {

using fortran::fint;

Ab13mdBound mu_upper_bound_ab13md(const ComplexMatrix& M, const std::vector<Ab13mdBlock>& blocks) {
  require(M.rows() == M.cols() && M.rows() > 0,
          "mu_upper_bound_ab13md: M must be square and non-empty, got {}x{}", M.rows(), M.cols());
  require(M.allFinite(), "mu_upper_bound_ab13md: M has non-finite entries (NaN or Inf)");
  require(!blocks.empty(), "mu_upper_bound_ab13md: no blocks (expected at least one)");
  Eigen::Index total = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    require(blocks[i].size >= 1, "mu_upper_bound_ab13md: block {} has size {} (expected ≥ 1)",
            i + 1, blocks[i].size);
    require(!blocks[i].real || blocks[i].size == 1,
            "mu_upper_bound_ab13md: real block {} has size {} (AB13MD accepts real scalars only)",
            i + 1, blocks[i].size);
    total += blocks[i].size;
  }
  require(total == M.rows(), "mu_upper_bound_ab13md: the block sizes sum to {}, M is {}x{}", total,
          M.rows(), M.cols());
  const fint n = static_cast<fint>(M.rows()), m = static_cast<fint>(blocks.size());
  std::vector<fint> sizes, types;
  for (const Ab13mdBlock& block : blocks) {
    sizes.push_back(block.size);
    types.push_back(block.real ? 1 : 2);
  }
  const fint real_blocks = static_cast<fint>(std::count(types.begin(), types.end(), 1));
  std::vector<double> x(static_cast<std::size_t>(std::max<fint>(1, m + real_blocks - 1)));
  Ab13mdBound result{.bound = 0.0, .d = Vector(n), .g = Vector(n)};
  std::vector<fint> iwork(static_cast<std::size_t>(std::max(4 * m - 2, n)));
  const fint ldwork = 2 * n * n * m - n * n + 9 * m * m + n * m + 11 * n + 33 * m - 11 + 5 * n;
  const fint lzwork = 6 * n * n * m + 12 * n * n + 6 * m + 6 * n - 3 + 3 * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<fortran::fcomplex> zwork(static_cast<std::size_t>(lzwork));
  fint info = 0;
  fortran::clear_argument_error();
  ab13md_("N", &n, M.data(), &n, &m, sizes.data(), types.data(), x.data(), &result.bound,
          result.d.data(), result.g.data(), iwork.data(), dwork.data(), &ldwork, zwork.data(),
          &lzwork, &info, 1);
  info = fortran::check_argument_error("AB13MD", info);
  require<NumericalError>(info == 0,
                          "mu_upper_bound_ab13md: AB13MD failed on the {}x{} matrix ({})", n, n,
                          info == 5 ? "a singular linear system in the D-scaling iteration"
                                    : "an eigenvalue or singular value computation did not "
                                      "converge");
  return result;
}

double mu_upper_bound_diagonal(const ComplexMatrix& M) {
  const std::vector<Ab13mdBlock> scalars(
      static_cast<std::size_t>(std::max<Eigen::Index>(M.rows(), 1)),
      Ab13mdBlock{.size = 1, .real = false});
  return mu_upper_bound_ab13md(M, scalars).bound;
}

}  // namespace quell
