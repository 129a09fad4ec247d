// A discrete state-space controller stepped one sample at a time (the difference equations of
// Franklin, Powell & Workman, Digital Control of Dynamic Systems, 3rd ed., 1998, §4.2).
#include "quell/simulation/sampled_controller.hpp"

#include "quell/base/error.hpp"

namespace quell {

StateSpaceController::StateSpaceController(StateSpace controller)
    : controller_(std::move(controller)) {
  require(controller_.is_discrete(),
          "StateSpaceController: the controller must be discrete (Ts > 0); discretize it with "
          "c2d first");
  reset();
}

void StateSpaceController::reset() {
  x_ = Vector::Zero(controller_.nx());
  next_ = Vector::Zero(controller_.nx());
}

void StateSpaceController::step(const Vector& y, Vector& u) {
  require(y.size() == measurements(), "StateSpaceController::step: y has {} entries, expected {}",
          y.size(), measurements());
  u.noalias() = controller_.C() * x_;
  u.noalias() += controller_.D() * y;
  next_.noalias() = controller_.A() * x_;
  next_.noalias() += controller_.B() * y;
  x_.swap(next_);
}

}  // namespace quell
