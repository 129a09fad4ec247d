// Modal assurance criterion and mode pairing (Allemang & Brown, "A correlation coefficient for
// modal vector analysis", 1st IMAC, 1982; Allemang, "The modal assurance criterion — twenty years
// of use and abuse", Sound and Vibration 37(8), 2003): MAC(a, b) = |aᴴb|² / ((aᴴa)(bᴴb)), 1 for
// parallel shapes, 0 for orthogonal ones. Pairing by the assignment of largest total MAC
// (Kuhn–Munkres: Kuhn, "The Hungarian method for the assignment problem", Naval Research
// Logistics Quarterly 2, 1955), so that a mode keeps its identity where frequencies cross.
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"

namespace quell {

// MAC(a_i, b_j) for the columns of a (rows × modes_a) and b (rows × modes_b): modes_a × modes_b,
// entries in [0, 1]. Real shapes (FE, normal modes) and complex ones (identified, non-proportional
// damping) alike. Throws InvalidArgument if a and b differ in rows, a column is zero, or an entry
// is not finite.
Matrix modal_assurance(const ComplexMatrix& a, const ComplexMatrix& b);
Matrix modal_assurance(const Matrix& a, const Matrix& b);

// For each mode i of a (each row of `mac`), the mode of b it is paired with, or −1: the
// one-to-one assignment of largest total MAC, pairs below `threshold` dropped (unpaired). O(k³)
// for k = max(rows, cols). Throws InvalidArgument if mac has an entry outside [0, 1] or
// threshold is outside [0, 1].
std::vector<int> pair_modes(const Matrix& mac, double threshold = 0.5);

}  // namespace quell
