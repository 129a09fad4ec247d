// LQG output feedback: the observer-based controller (Luenberger observer with the Kalman gain;
// Anderson & Moore, Optimal Control: Linear Quadratic Methods, 1990, §8.2; MATLAB lqgreg) and
// its closed loop with a plant through quell::feedback; the separation principle (eigenvalues
// eig(A − BK) ∪ eig(A − LC)) is what the closed loop must show.
#include "quell/control/lqg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

double pole_margin(const ComplexVector& poles, bool discrete) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const Complex& pole : poles)
    worst = std::max(worst, discrete ? std::abs(pole) - 1.0 : pole.real());
  return worst;
}

std::vector<Eigen::Index> all_indices(Eigen::Index count) {
  std::vector<Eigen::Index> indices(static_cast<std::size_t>(count));
  for (Eigen::Index k = 0; k < count; ++k) indices[static_cast<std::size_t>(k)] = k;
  return indices;
}

}  // namespace

StateSpace lqg_regulator(const StateSpace& plant, const Matrix& K, const Matrix& L) {
  const Eigen::Index n = plant.nx(), m = plant.nu(), p = plant.ny();
  require(K.rows() == m && K.cols() == n,
          "lqg_regulator: K must be {}x{} (controls x states), got {}x{}", m, n, K.rows(),
          K.cols());
  require(L.rows() == n && L.cols() == p,
          "lqg_regulator: L must be {}x{} (states x measurements), got {}x{}", n, p, L.rows(),
          L.cols());
  require(K.allFinite() && L.allFinite(), "lqg_regulator: K and L must be finite");
  const Matrix& A = plant.A();
  const Matrix& B = plant.B();
  const Matrix& C = plant.C();
  const Matrix& D = plant.D();
  Matrix Ak = A - B * K - L * C + L * D * K;
  StateSpace controller(std::move(Ak), L, -K, Matrix::Zero(m, p), plant.Ts());
  return controller.with_input_names(plant.output_names())
      .with_output_names(plant.input_names())
      .with_state_names(numbered_names("xhat", n));
}

ClosedLoop close_loop(const StateSpace& plant, const StateSpace& controller,
                      const std::vector<Eigen::Index>& control_inputs,
                      const std::vector<Eigen::Index>& measured_outputs) {
  require(static_cast<Eigen::Index>(control_inputs.size()) == controller.ny(),
          "close_loop: {} control inputs given, the controller has {} outputs",
          control_inputs.size(), controller.ny());
  require(static_cast<Eigen::Index>(measured_outputs.size()) == controller.nu(),
          "close_loop: {} measured outputs given, the controller has {} inputs",
          measured_outputs.size(), controller.nu());
  // u = v + controller(y): positive feedback, the controller carries its own sign (u = −K x̂).
  StateSpace sys = feedback(plant, controller, control_inputs, measured_outputs, +1);
  ComplexVector poles = quell::poles(sys);
  const double margin = pole_margin(poles, sys.is_discrete());
  return {std::move(sys), std::move(poles), margin < 0.0, margin};
}

LqgDesign lqg(const StateSpace& plant, const LqgWeights& w) {
  LqrResult regulator = lqr(plant, w.Q, w.R, w.N);
  LqeResult estimator = lqe(plant, w.G.size() == 0 ? plant.B() : w.G, w.Qn, w.Rn, w.Nn);
  StateSpace controller = lqg_regulator(plant, regulator.K, estimator.L);
  ClosedLoop loop = close_loop(plant, controller, all_indices(plant.nu()), all_indices(plant.ny()));
  require<NumericalError>(loop.stable,
                          "lqg: the closed loop of the plant and the controller is not stable "
                          "(largest pole margin {:.3g}); the loop is numerically degenerate",
                          loop.worst_pole_margin);
  return {std::move(controller), std::move(regulator), std::move(estimator), std::move(loop.poles)};
}

}  // namespace quell
