// The moving arm's closed loop: the frozen-pose LPV plant interpolated along a minimum-jerk move
// (Flash & Hogan 1985), the controller at each instant's pose, classical RK4 (Hairer, Nørsett,
// Wanner, Solving ODEs I, §II.1) with the disturbance held over each step.
#include "quell/schedule/moving_loop.hpp"

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/schedule/grid_interpolation.hpp"
#include "quell/signal/rms.hpp"

namespace quell {
namespace {

// A state beyond this has left any physical range: the loop diverged.
constexpr double kDivergence = 1e12;

// The loop's right-hand side at one instant: plant and controller frozen at θ(t).
struct FrozenRates {
  StateSpace plant, controller;
  Eigen::Index controls;

  // [xp'; xc'] for x = [xp; xc] under disturbance d; u and y of x.
  Vector rates(const Vector& x, const Vector& d, Vector* u_out = nullptr,
               Vector* y_out = nullptr) const {
    const Eigen::Index np = plant.nx(), nc = controller.nx();
    const Vector u = controller.C() * x.tail(nc);
    Vector input(plant.nu());
    input << u, d;
    const Vector y = plant.C() * x.head(np) + plant.D() * input;
    Vector dx(np + nc);
    dx << plant.A() * x.head(np) + plant.B() * input,
        controller.A() * x.tail(nc) + controller.B() * y;
    if (u_out != nullptr) *u_out = u;
    if (y_out != nullptr) *y_out = y;
    return dx;
  }
};

}  // namespace

double joint_position(const JointMove& move, double t) {
  const double tau = std::clamp(t / move.duration, 0.0, 1.0);
  return move.from +
         (move.to - move.from) * tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

MovingLoop simulate_moving_loop(const std::vector<double>& grid,
                                const std::vector<StateSpace>& plants, Eigen::Index controls,
                                const std::function<StateSpace(double)>& controller_at,
                                const JointMove& move, const Matrix& disturbance, double dt) {
  require(!plants.empty() && plants.size() == grid.size(),
          "simulate_moving_loop: {} grid values but {} plants", grid.size(), plants.size());
  const StateSpace& first = plants.front();
  require(!first.is_discrete(), "simulate_moving_loop: the plants must be continuous");
  require(controls >= 1 && controls <= first.nu() && disturbance.cols() == first.nu() - controls,
          "simulate_moving_loop: {} controls and {} disturbance columns for plants of {} inputs",
          controls, disturbance.cols(), first.nu());
  require(dt > 0.0 && std::isfinite(dt), "simulate_moving_loop: dt must be > 0, got {}", dt);
  require(move.duration > 0.0, "simulate_moving_loop: the move's duration must be > 0, got {}",
          move.duration);
  const auto frozen = [&](double t) {
    const double pose = joint_position(move, t);
    FrozenRates f{interpolate(plants, grid_interval(grid, pose, "move")), controller_at(pose),
                  controls};
    require(!f.controller.is_discrete() && f.controller.nu() == first.ny() &&
                f.controller.ny() == controls && f.controller.D().isZero(0.0),
            "simulate_moving_loop: the controller at {} must be continuous, {} outputs → {} "
            "controls, D = 0 (found {} → {})",
            pose, first.ny(), controls, f.controller.nu(), f.controller.ny());
    return f;
  };
  const Eigen::Index samples = disturbance.rows();
  MovingLoop r{.t = Vector(samples),
               .pose = Vector(samples),
               .y = Matrix(samples, first.ny()),
               .u = Matrix(samples, controls)};
  FrozenRates at = frozen(0.0);
  Vector x = Vector::Zero(first.nx() + at.controller.nx());
  Eigen::Index k = 0;
  for (; k < samples; ++k) {
    const double t = double(k) * dt;
    const Vector d = disturbance.row(k).transpose();
    Vector u, y;
    const Vector k1 = at.rates(x, d, &u, &y);
    r.t(k) = t;
    r.pose(k) = joint_position(move, t);
    r.u.row(k) = u.transpose();
    r.y.row(k) = y.transpose();
    if (!x.allFinite() || x.cwiseAbs().maxCoeff() > kDivergence) {
      r.diverged = true;
      break;
    }
    const FrozenRates half = frozen(t + dt / 2);
    const Vector k2 = half.rates(x + dt / 2 * k1, d);
    const Vector k3 = half.rates(x + dt / 2 * k2, d);
    FrozenRates next = frozen(t + dt);
    const Vector k4 = next.rates(x + dt * k3, d);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    at = std::move(next);
  }
  const Eigen::Index run = std::min(k + 1, samples);
  r.rms = Vector(first.ny());
  for (Eigen::Index j = 0; j < first.ny(); ++j) r.rms(j) = rms(r.y.col(j).head(run));
  r.peak_u = r.u.topRows(run).cwiseAbs().colwise().maxCoeff().transpose();
  return r;
}

}  // namespace quell
