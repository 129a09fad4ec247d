// Modal truncation (e.g. Gawronski, "Dynamics and Control of Structures: A Modal Approach",
// Springer 1998, §6): in modal coordinates the modes are decoupled, so dropping the trailing
// diagonal blocks of A with their B rows and C columns keeps the first modes exactly.
#include "quell/reduction/modal_truncation.hpp"

#include <numeric>

#include "quell/analysis/gram.hpp"
#include "quell/base/error.hpp"
#include "quell/reduction/modred.hpp"

namespace quell {

StateSpace modal_truncation(const StateSpace& sys, Eigen::Index modes) {
  const auto blocks = modal_blocks(sys.A());
  require(blocks.has_value(),
          "modal truncation: the model's A ({}x{}) must be modal (block diagonal with 1x1 and 2x2 "
          "blocks, exact zeros elsewhere)",
          sys.nx(), sys.nx());
  const Eigen::Index count = std::ssize(*blocks);
  require(modes >= 0 && modes <= count, "modal truncation: {} modes requested, the model has {}",
          modes, count);
  const Eigen::Index kept =
      std::accumulate(blocks->begin(), blocks->begin() + modes, Eigen::Index{0});
  std::vector<Eigen::Index> eliminate(static_cast<std::size_t>(sys.nx() - kept));
  std::iota(eliminate.begin(), eliminate.end(), kept);
  return modred(sys, eliminate, ModredMethod::truncate);
}

}  // namespace quell
