// The scheduled controller as a sampled controller runs it (docs/schedule.md "The sampled
// scheduled controller"): each grid point's observer-based controller (lqg_regulator of Pᵢ, Kᵢ,
// Lᵢ) discretized by zero-order hold — x̂[k] is then the same modal estimate x̂(kTs) at every
// point, so the point controllers stay on the aligned basis — and the discrete controller at θ
// the multilinear interpolation of the point controllers' (A, B, C, D) (Rugh & Shamma,
// Automatica 36(10), 2000, §4.2 "interpolated controller coefficients"; Numerical Recipes 3rd
// ed. §3.6), θ clamped to the grid. This is what the generated C of a schedule computes
// (codegen/scheduled_c99_emitter.hpp), in double.
//
//   const DiscreteSchedule d = discretize_schedule(c, 1e-3);
//   ScheduledSampledController k(d);   // y = [measurements; scheduling variables]
//   k.step(y, u);
#pragma once

#include <vector>

#include "quell/schedule/scheduled_controller.hpp"
#include "quell/simulation/sampled_controller.hpp"

namespace quell {

struct DiscreteSchedule {
  ScheduleGrid grid;
  // At each grid point (grid_point's numbering): the discrete controller, inputs the plant's
  // measurements, outputs its controls; the same sizes, names and Ts at every point.
  std::vector<StateSpace> controllers;
};

// Throws InvalidArgument "schedule NAME: …" for a grid check_grid refuses, not one controller
// per grid point, a controller that is continuous or not of the first's sizes and Ts.
void check_discrete_schedule(const DiscreteSchedule& d);

// Throws InvalidArgument as check_schedule, for Ts not finite and > 0.
DiscreteSchedule discretize_schedule(const ScheduledController& c, double Ts);

// Each value clamped to its variable's grid [first, last]. Throws InvalidArgument for not one
// value per variable or a value that is not finite.
std::vector<double> clamped_to_grid(const ScheduleGrid& grid, std::vector<double> values);

// The discrete controller at `values` (clamped to the grid): the point controllers' matrices
// interpolated on the cell's corners. Throws as clamped_to_grid.
StateSpace discrete_controller_at(const DiscreteSchedule& d, const std::vector<double>& values);

// The discrete schedule run in double precision, its input the measurements followed by the
// scheduling variables (p + v entries: the joint encoders read with the sensors): at each sample
// the controller at the clamped θ, u = C(θ) x + D(θ) y, x ← A(θ) x + B(θ) y.
class ScheduledSampledController final : public SampledController {
 public:
  // Throws InvalidArgument as check_discrete_schedule.
  explicit ScheduledSampledController(DiscreteSchedule d);

  Eigen::Index measurements() const override;  // p + v
  Eigen::Index commands() const override;
  double Ts() const override;
  void reset() override;
  void step(const Vector& y, Vector& u) override;

 private:
  DiscreteSchedule d_;
  Vector x_;
};

}  // namespace quell
