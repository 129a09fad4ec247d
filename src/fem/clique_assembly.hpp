// Assembly of sparse symmetric matrices from cliques: each clique (an element, a lumped mass, a
// spring) is a dense symmetric block over a short list of DOFs, and the matrix is the sum of the
// blocks. The compressed-column pattern of the sum is built once from the DOF lists (Davis,
// "Direct Methods for Sparse Linear Systems", SIAM 2006, ch. 2: column counts and their cumulative
// sum as in cs_compress, each column's rows gathered through a marker array as in cs_scatter) and
// shared by the stiffness and the mass; the values are summed in place, column range by column
// range (Cook, Malkus, Plesha and Witt, "Concepts and Applications of Finite Element Analysis",
// 4th ed., §2.5).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <span>
#include <vector>

namespace quell::fem {

// At most this many DOFs in one clique: a 3D element end has 3 translations, 3 node rotations and
// a hinge's own rotation.
inline constexpr int kMaxCliqueDofs = 14;

// A clique's block, at most kMaxCliqueDofs square, in fixed-capacity storage (no heap).
using CliqueMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                   kMaxCliqueDofs, kMaxCliqueDofs>;

// The cliques' DOF lists, stored flat: clique c is dofs[start[c] … start[c + 1]).
class Cliques {
 public:
  Cliques() = default;
  // Reserves room for `cliques` cliques of `dofs` DOFs in all.
  void reserve(std::size_t cliques, std::size_t dofs);
  // Appends a clique; its DOFs must be distinct, and at most kMaxCliqueDofs.
  void add(std::span<const int> dofs);
  int size() const { return int(start_.size()) - 1; }
  std::span<const int> operator[](int c) const {
    return {dofs_.data() + start_[std::size_t(c)],
            std::size_t(start_[std::size_t(c) + 1] - start_[std::size_t(c)])};
  }

 private:
  std::vector<int> start_{0};
  std::vector<int> dofs_;
};

// The n × n pattern (every value 0) of the sum of the cliques' blocks, compressed columns with
// sorted row indices. DOFs must lie in [0, n). O(Σ_j Σ_{c ∋ j} |c|) work over `threads` threads.
Eigen::SparseMatrix<double> clique_pattern(Eigen::Index n, const Cliques& cliques, int threads);

// Writes clique c's two symmetric blocks (|c| × |c|, rows and columns in the order of cliques[c])
// to K and M. Called concurrently from several threads, possibly more than once per clique.
using CliqueBlocks = std::function<void(int c, CliqueMatrix& K, CliqueMatrix& M)>;

// K = Σ_c K_c and M = Σ_c M_c, in place: on entry K and M both hold clique_pattern of the same
// cliques. (Eigen 3.4's SparseMatrix has no move, so the matrices are not returned: a copy of a
// 10⁶-DOF K costs 0.2 GB of fresh pages.) Each entry sums its cliques' contributions in clique
// order whatever the thread count, so the result is the same bit for bit for every `threads`,
// and exactly symmetric when the blocks are. Exceptions of `blocks` propagate.
void assemble_cliques(const Cliques& cliques, const CliqueBlocks& blocks, int threads,
                      Eigen::SparseMatrix<double>& K, Eigen::SparseMatrix<double>& M);

}  // namespace quell::fem
