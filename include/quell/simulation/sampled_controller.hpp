// A controller as a real-time loop runs it: one call per sample, the measurements in, the
// commands out, the state kept inside. The sampled-data loop simulation (hardware_loop.hpp)
// drives any implementation: a discrete state-space model in double precision
// (StateSpaceController), or the generated C code compiled and loaded for the host-in-the-loop
// check (codegen).
//
//   StateSpaceController k(c2d(K, 1e-3, {.method = Discretization::tustin}));
//   k.reset();
//   k.step(y, u);  // u = C x + D y, then x ← A x + B y
#pragma once

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

class SampledController {
 public:
  virtual ~SampledController() = default;
  virtual Eigen::Index measurements() const = 0;  // length of y
  virtual Eigen::Index commands() const = 0;      // length of u
  virtual double Ts() const = 0;                  // sample time [s], > 0
  // Back to the initial (zero) state.
  virtual void reset() = 0;
  // One sample: u (resized to commands()) from y (measurements() long) and the state, then the
  // state update. Throws InvalidArgument for a y of the wrong length.
  virtual void step(const Vector& y, Vector& u) = 0;
};

// A discrete StateSpace run in double precision: u = C x + D y, x ← A x + B y.
class StateSpaceController final : public SampledController {
 public:
  // Throws InvalidArgument for a continuous model.
  explicit StateSpaceController(StateSpace controller);

  Eigen::Index measurements() const override { return controller_.nu(); }
  Eigen::Index commands() const override { return controller_.ny(); }
  double Ts() const override { return controller_.Ts(); }
  void reset() override;
  void step(const Vector& y, Vector& u) override;

  const StateSpace& model() const { return controller_; }

 private:
  StateSpace controller_;
  Vector x_, next_;
};

}  // namespace quell
