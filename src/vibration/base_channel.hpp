// The base-acceleration → output channel of a model with quell's base states (private to the
// vibration module): the checks shared by the harmonic and the random transmissibility.
#pragma once

#include <string_view>

#include "quell/lti/state_space.hpp"

namespace quell::detail {

struct BaseChannel {
  StateSpace acceleration;   // SISO a_b → output, every state of the model kept
  Eigen::Index x_state = 0;  // positions of the base states NAME_x, NAME_v
  Eigen::Index v_state = 0;
};

// Throws InvalidArgument as base_displacement_model (transmissibility.hpp) documents.
BaseChannel base_channel(const StateSpace& sys, std::string_view base_input,
                         std::string_view output);

// ω²|G(jω)| of the SISO acceleration channel at each ω (rad/s, > 0).
Vector displacement_ratio(const StateSpace& acceleration, const Vector& w);

}  // namespace quell::detail
