// The loop of a plant under a controller in negative feedback (u = −K y), private to the robust
// module: robstab and wcgain close the uncertain plant's P with it (Zhou, Doyle & Glover 1996,
// §10.1: Fl(P, −K)).
#pragma once

#include "quell/lti/interconnect.hpp"
#include "quell/lti/state_space.hpp"

namespace quell::robust_detail {

// u = −K y around P's last K.ny() inputs and last K.nu() outputs: Fl(P, −K).
inline StateSpace negative_feedback_loop(const StateSpace& P, const StateSpace& K) {
  return lft(P, StateSpace(K.A(), K.B(), -K.C(), -K.D(), K.Ts()));
}

}  // namespace quell::robust_detail
