// The pieces of mussv, private to the robust module: the scaled eigenvalue problem of the D/G
// upper bound, quell's own minimization of it, and the power-iteration lower bound.
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/robust/block_structure.hpp"
#include "quell/robust/mussv.hpp"

namespace quell::robust_detail {

// The bounds are taken as met when the upper is within this (relative) of the lower: the D/G
// minimization and the lower bound's restarts and sweeps stop there (AB13MD's bound is itself
// accurate to ~1e-6).
inline constexpr double kBoundsMet = 1e-6;

// Where block i sits: its rows of Δ (= columns of M) start at `r`, its columns of Δ (= rows of
// M) at `c`.
struct BlockOffset {
  Eigen::Index r = 0, c = 0;
};
std::vector<BlockOffset> block_offsets(const BlockStructure& blocks);

// The scalings as X_i = D_i² (1×1 for a full block, n×n for a repeated scalar) and G_i (n×n,
// zero unless real) assembled into X_c (Σc×Σc), X_r (Σr×Σr) and G (Σr×Σc).
struct AssembledScalings {
  ComplexMatrix Xc, Xr, G;
};
AssembledScalings assemble_scalings(const BlockStructure& blocks,
                                    const std::vector<ComplexMatrix>& X,
                                    const std::vector<ComplexMatrix>& G);

// The generalized eigenvalues λ (ascending) and eigenvectors V (Vᴴ X_r V = I) of the pencil
// (Mᴴ X_c M + j(G M − Mᴴ Gᴴ), X_r); the scaled bound is √max(λ_max, 0). Throws InvalidArgument
// if X_r is not positive definite.
struct ScaledPencil {
  Vector lambda;
  ComplexMatrix V;
};
ScaledPencil scaled_pencil(const ComplexMatrix& M, const AssembledScalings& scalings);

// The D/G upper bound minimized over Hermitian X_i > 0 and G_i (Young, Newlin & Doyle 1995) for
// any structure: upper, D and G filled in, the rest of the result untouched. The minimization
// stops early once the bound is within 1e-6 (relative) of `lower`, a known lower bound (0: none).
void mu_upper_bound_dg(const ComplexMatrix& M, const BlockStructure& blocks, double lower,
                       MussvResult& result);

// The power-iteration lower bound: lower and Delta filled in, the rest untouched. The restarts
// and the real sweeps stop once the bound is within 1e-6 of `upper`, a known upper bound (inf:
// none).
void mu_lower_bound_power(const ComplexMatrix& M, const BlockStructure& blocks,
                          const MussvOptions& options, double upper, MussvResult& result);

// μ's upper bound alone, as mussv computes it (AB13MD where it accepts the structure, the D/G
// minimization otherwise), for M fitting the structure (not checked): 0 for M = 0.
double mu_upper_bound(const ComplexMatrix& M, const BlockStructure& blocks);
// The same bound with the scalings that certify it: upper, D, G and method filled in (D = I,
// G = 0 for M = 0), no lower bound.
MussvResult mu_upper_bound_scalings(const ComplexMatrix& M, const BlockStructure& blocks);

}  // namespace quell::robust_detail
