// A stable, minimum-phase SISO rational function fitted to magnitude data over frequency (SLICOT
// SB10YD: the complex cepstrum of Oppenheim & Schafer, "Discrete-Time Signal Processing", 1989,
// gives the minimum-phase response of the magnitude, then a least-squares fit of the chosen order;
// Balas, Doyle, Glover, Packard & Smith, μ-Analysis and Synthesis Toolbox, 1998: the D scales of
// D–K iteration).
#pragma once

#include "quell/linalg/types.hpp"

namespace quell {

// d(s) = Cᵀ (sI − A)⁻¹ B + D, continuous time: A n×n (upper Hessenberg), B and C of n entries,
// every pole (of A) and zero (of A − B Cᵀ / D) with Re < 0.
struct MinimumPhaseFit {
  Matrix A;
  Vector B, C;
  double D = 0.0;
};

// The fit of |d(jω)| ≈ magnitude at the frequencies w (rad/s, ≥ 0, ascending, at least 2 and at
// least order + 1 points; magnitude > 0, finite) of the given order (≥ 0; the order returned may
// be lower when SB10YD cancels). Throws InvalidArgument for sizes or values out of range (naming
// them), NumericalError when SB10YD fails (its reason). SB10YD reaches MB01PD's SAVE'd state
// (docs/architecture.md, Threads), so calls are serialized by one mutex.
MinimumPhaseFit fit_minimum_phase(const Vector& w, const Vector& magnitude, int order);

}  // namespace quell
