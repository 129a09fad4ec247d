// Modal truncation: the first k modes of a modal model (the thesis's "Truncated" model: the first
// 2k rows and columns of the full A, sections 3.8 and Appendices K–M).
#pragma once

#include "quell/lti/state_space.hpp"

namespace quell {

// Keeps the first `modes` diagonal blocks of a modal A (quell::modal_blocks), with their B rows
// and C columns and D (rigid modes among them stay). Throws InvalidArgument when A is not modal
// or modes is outside 0..(number of modes).
StateSpace modal_truncation(const StateSpace& sys, Eigen::Index modes);

}  // namespace quell
