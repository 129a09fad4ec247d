// Fu(P, Δ) as the lower LFT of P with its channels reordered (Zhou, Doyle & Glover 1996, §10.1):
// [z; y] = P [w; u], w = Δ z.
#include "quell/robust/upper_lft.hpp"

#include <numeric>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {

StateSpace upper_lft(const StateSpace& P, const Matrix& Delta) {
  const Index r = Delta.rows(), q = Delta.cols();
  require(r <= P.nu() && q <= P.ny(),
          "upper_lft: Delta is {}x{} but P has {} inputs and {} outputs (expected at most)", r, q,
          P.nu(), P.ny());
  require(Delta.allFinite(), "upper_lft: Delta has non-finite entries (NaN or Inf)");
  // [y; z] = P' [u; w]: the w inputs and z outputs last, for the lower LFT with K = Δ.
  std::vector<Index> outputs(static_cast<std::size_t>(P.ny())),
      inputs(static_cast<std::size_t>(P.nu()));
  std::iota(outputs.begin(), outputs.end(), Index{0});
  std::iota(inputs.begin(), inputs.end(), Index{0});
  std::rotate(outputs.begin(), outputs.begin() + q, outputs.end());
  std::rotate(inputs.begin(), inputs.begin() + r, inputs.end());
  return lft(subsystem(P, outputs, inputs), StateSpace::gain(Delta, P.Ts()));
}

}  // namespace quell
