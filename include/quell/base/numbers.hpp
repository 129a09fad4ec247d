// Mathematical constants the modules share (beside <numbers>).
#pragma once

#include <numbers>

namespace quell {

inline constexpr double two_pi = 2.0 * std::numbers::pi;

}  // namespace quell
