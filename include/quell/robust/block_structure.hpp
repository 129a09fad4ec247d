// The block structure of an uncertainty Δ = diag(Δ₁, …, Δₖ) in MATLAB's mussv notation (Packard &
// Doyle, "The complex structured singular value", Automatica 29, 1993, §4; Young, Newlin & Doyle,
// "μ analysis with real parametric uncertainty", CDC 1991, for the real blocks).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace quell {

enum class BlockKind {
  full_complex,      // "n,m": a full complex n×m block
  repeated_complex,  // "n,0": δ I_n, δ ∈ ℂ
  repeated_real,     // "-n,0": δ I_n, δ ∈ ℝ
};

struct UncertaintyBlock {
  BlockKind kind = BlockKind::full_complex;
  int rows = 1;  // of Δᵢ
  int cols = 1;  // of Δᵢ (= rows for a repeated scalar)
};

using BlockStructure = std::vector<UncertaintyBlock>;

// Parses "r1,c1;r2,c2;…" (spaces allowed around the numbers): one row per block, `n,m` with
// n, m ≥ 1 a full complex n×m block, `n,0` a repeated complex scalar δ I_n, `-n,0` a repeated
// real scalar. Throws InvalidArgument naming the row and what is wrong (not two integers, a zero
// row count, a negative column count, a real block that is not `-n,0`, an empty structure).
BlockStructure parse_block_structure(std::string_view text);

// The structure in the same notation ("1,1;-2,0").
std::string to_string(const BlockStructure& blocks);

// Δ is perturbation_rows × perturbation_cols (the sums of the blocks' rows and columns); the
// matrix M of det(I − MΔ) is perturbation_cols × perturbation_rows.
Eigen::Index perturbation_rows(const BlockStructure& blocks);
Eigen::Index perturbation_cols(const BlockStructure& blocks);
bool has_real_blocks(const BlockStructure& blocks);

// Throws InvalidArgument "WHAT is R×C but the block structure S needs Σc×Σr (...)" unless M of
// that size fits the structure (or the structure is empty or has a block of size < 1).
void check_block_structure(const BlockStructure& blocks, Eigen::Index rows, Eigen::Index cols,
                           std::string_view what);

}  // namespace quell
