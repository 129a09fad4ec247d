// Bounds on the structured singular value μ_Δ(M) = 1 / min{σ̄(Δ) : Δ ∈ 𝚫, det(I − MΔ) = 0} of a
// constant complex matrix (MATLAB mussv): the upper bound by D/G scaling (Fan, Tits & Doyle,
// IEEE TAC 36, 1991; Packard & Doyle, Automatica 29, 1993, §9; Young, Newlin & Doyle, "Computing
// bounds for the mixed μ problem", Int. J. Robust Nonlinear Control 5, 1995), the lower bound by
// a power iteration (Packard, Fan & Doyle, CDC 1988; Young & Doyle, "A lower bound for the mixed
// μ problem", IEEE TAC 42, 1997) that returns the perturbation it found.
#pragma once

#include <cstdint>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/robust/block_structure.hpp"

namespace quell {

struct MussvOptions {
  // Random restarts of the lower bound's power iteration (beside its deterministic start), drawn
  // from a generator seeded with `seed`: the same inputs give the same bounds.
  int restarts = 4;
  std::uint64_t seed = 1;
};

enum class MuUpperMethod {
  zero,        // M = 0: μ = 0
  ab13md,      // SLICOT AB13MD: full complex blocks (non-square ones padded) and real scalars
  dg_scaling,  // quell's own minimization over Hermitian D > 0 and G (repeated scalars)
};

struct MussvResult {
  double upper = 0.0;  // μ ≤ upper
  double lower = 0.0;  // lower ≤ μ: 1/σ̄(Delta) for the Delta below, 0 if none was found
  // The scalings certifying the upper bound, one per block (see mu_scaled_bound): D_i
  // Hermitian > 0 (1×1 for a full block, n×n for a repeated scalar), G_i Hermitian (n×n, zero
  // unless the block is real).
  std::vector<ComplexMatrix> D, G;
  // A worst perturbation, perturbation_rows × perturbation_cols, block diagonal in the
  // structure, with σ̄(Delta) = 1/lower and det(I − M·Delta) = 0 (zero if lower = 0).
  ComplexMatrix Delta;
  MuUpperMethod method = MuUpperMethod::zero;
};

// μ bounds of M (Σc × Σr for blocks of Σr rows and Σc columns) for the structure. The upper
// bound is AB13MD's where every block is one it accepts (a full complex block, a scalar), the
// D/G-scaling minimum of mu_scaled_bound otherwise; lower ≤ μ ≤ upper, both 0 for M = 0.
// Throws InvalidArgument if M does not fit the structure (check_block_structure) or is not
// finite; NumericalError if AB13MD fails.
MussvResult mussv(const ComplexMatrix& M, const BlockStructure& blocks,
                  const MussvOptions& options = {});

// The upper bound certified by scalings (Fan, Tits & Doyle 1991): the least β ≥ 0 with
// Mᴴ D_c² M + j(G M − Mᴴ Gᴴ) − β² D_r² ≤ 0, where D_c (Σc×Σc) and D_r (Σr×Σr) are block
// diagonal with D_i (times I for a full block's columns or rows) and G (Σr×Σc) is block diagonal
// with G_i; μ_Δ(M) ≤ this β for any such D > 0 and G. Throws InvalidArgument if a scaling's size
// or kind does not fit its block, or a D_i is not positive definite.
double mu_scaled_bound(const ComplexMatrix& M, const BlockStructure& blocks,
                       const std::vector<ComplexMatrix>& D, const std::vector<ComplexMatrix>& G);

}  // namespace quell
