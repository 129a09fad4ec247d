// A robust-performance problem for the μ-synthesis tests (tests/robust, tests/cli): the chain of
// series_spring_chain.hpp with its ground spring k₀ ∈ [50, 150] and the middle mass
// m₁ ∈ [0.5, 1.5] uncertain (the exact LFT, two real scalars), the disturbance force d and the
// control force u on m₂, its position measured with noise (robust_performance_plant.hpp):
//   inputs [w₁; w₂; d; n; u], outputs [z₁; z₂; We·x₂; Wu·u; x₂ + Wn·n],
// for Δ = diag(δ_k₀, δ_m₁, Δp), Δp a full complex 2×2 block [d; n] ← [We x₂; Wu u]
// ("-1,0;-1,0;2,2"). One control, one measurement.
#pragma once

#include "quell_test/robust_performance_plant.hpp"
#include "robust/series_spring_chain.hpp"

namespace quell::testing {

inline constexpr const char* kRobustPerformanceBlocks = "-1,0;-1,0;2,2";

// The weights: x₂ of 1/We = 2 cm per unit force, 1/Wu = 10 units of force, 1 mm of noise.
inline StateSpace robust_performance_chain(double We = 50.0, double Wu = 0.1, double Wn = 1e-3) {
  const UncertainModel plant =
      uncertain_second_order(series_spring_chain_with_channel(100.0),
                             {spring(uncertain_range("k0", 100.0, 50.0, 150.0), 0, -1, 3),
                              lumped_mass(uncertain_range("m1", 1.0, 0.5, 1.5), {1}, 3)});
  return robust_performance_plant(plant, 1, 1,
                                  {.We = diagonal_gain(Vector::Constant(1, We)),
                                   .Wu = diagonal_gain(Vector::Constant(1, Wu)),
                                   .Wn = diagonal_gain(Vector::Constant(1, Wn))});
}

}  // namespace quell::testing
