// Controllers (include/quell/control/): lqr, lqe, lqg, makeweight, augw, hinfsyn, mixsyn, with
// python-control's argument order where it has the function (lqr(sys, Q, R, N) returning
// K, S, E when unpacked; hinfsyn(P, nmeas, ncon)).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "quell/control/augw.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/lqe.hpp"
#include "quell/control/lqg.hpp"
#include "quell/control/lqr.hpp"
#include "quell/control/makeweight.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

using OptionalMatrix = std::optional<Matrix>;
using OptionalModel = std::optional<StateSpace>;

HinfOptions hinf_options(double gamma_tol, double gamma_min, double gamma_max, double shift,
                         double gamma = 0.0) {
  return {.gamma_min = gamma_min,
          .gamma_max = gamma_max,
          .gamma_tol = gamma_tol,
          .shift = shift,
          .gamma = gamma};
}

AugwOptions augw_options(std::vector<Eigen::Index> disturbance_inputs, double sensor_noise) {
  return {.disturbance_inputs = std::move(disturbance_inputs), .sensor_noise = sensor_noise};
}

}  // namespace

void bind_control(nb::module_& m) {
  nb::class_<LqrResult>(m, "LqrResult", "u = -K x; unpacks as K, S, E (python-control's lqr).")
      .def_ro("K", &LqrResult::K, "m x n gain")
      .def_ro("X", &LqrResult::X, "n x n stabilizing Riccati solution")
      .def_ro("poles", &LqrResult::poles, "eigenvalues of A - B K")
      .def_ro("residual", &LqrResult::residual, "relative residual of the Riccati equation")
      .def("__iter__", [](nb::handle self) {
        return nb::iter(nb::make_tuple(self.attr("K"), self.attr("X"), self.attr("poles")));
      });
  m.def(
      "lqr",
      [](const StateSpace& sys, const Matrix& Q, const Matrix& R, const OptionalMatrix& N) {
        return lqr(sys, Q, R, N.value_or(Matrix()));
      },
      "sys"_a, "Q"_a, "R"_a, "N"_a = nb::none(), nb::call_guard<nb::gil_scoped_release>(),
      "Linear-quadratic regulator for x' = A x + B u (dlqr for a discrete sys) minimizing "
      "x'Qx + u'Ru + 2x'Nu: Q n x n, R m x m, N n x m (None: 0). Raises InvalidArgument naming "
      "the violated condition (sizes, symmetry, R > 0, (A, B) stabilizable with the mode that "
      "is not), NumericalError when the Riccati solve fails or its residual exceeds 1e-8.");

  nb::class_<LqeResult>(m, "LqeResult", "Observer gain; unpacks as L, P, E (python-control).")
      .def_ro("L", &LqeResult::L, "n x p observer gain")
      .def_ro("P", &LqeResult::P, "n x n error covariance")
      .def_ro("poles", &LqeResult::poles, "eigenvalues of A - L C")
      .def_ro("residual", &LqeResult::residual)
      .def("__iter__", [](nb::handle self) {
        return nb::iter(nb::make_tuple(self.attr("L"), self.attr("P"), self.attr("poles")));
      });
  m.def(
      "lqe",
      [](const StateSpace& sys, const Matrix& G, const Matrix& QN, const Matrix& RN,
         const OptionalMatrix& NN) { return lqe(sys, G, QN, RN, NN.value_or(Matrix())); },
      "sys"_a, "G"_a, "QN"_a, "RN"_a, "NN"_a = nb::none(), nb::call_guard<nb::gil_scoped_release>(),
      "Kalman gain of x' = Ax + Bu + Gw, y = Cx + Du + v with E{ww'} = QN (g x g), E{vv'} = RN "
      "(p x p), E{wv'} = NN (g x p, None: 0); G n x g. Raises as lqr, in the estimator's words "
      "((A, C) detectable).");

  nb::class_<LqgDesign>(m, "LqgDesign", "An LQG controller from the measurements to the controls.")
      .def_ro("controller", &LqgDesign::controller)
      .def_ro("regulator", &LqgDesign::regulator)
      .def_ro("estimator", &LqgDesign::estimator)
      .def_ro("closed_loop_poles", &LqgDesign::closed_loop_poles);
  m.def(
      "lqg",
      [](const StateSpace& sys, const Matrix& Q, const Matrix& R, const Matrix& QN,
         const Matrix& RN, const OptionalMatrix& G) {
        return lqg(sys, {.Q = Q, .R = R, .G = G.value_or(Matrix()), .Qn = QN, .Rn = RN});
      },
      "sys"_a, "Q"_a, "R"_a, "QN"_a, "RN"_a, "G"_a = nb::none(),
      nb::call_guard<nb::gil_scoped_release>(),
      "LQG regulator: lqr(sys, Q, R), lqe(sys, G, QN, RN) (G None: B, noise on the controls) "
      "and the observer-based controller x^' = (A - BK - LC + LDK) x^ + L y, u = -K x^. Raises "
      "as lqr and lqe; NumericalError when the assembled loop is not stable.");

  m.def(
      "makeweight",
      [](double dcgain, double frequency, double hfgain, double magnitude, int order, double Ts) {
        return makeweight(dcgain, {.frequency = frequency, .magnitude = magnitude}, hfgain, order,
                          Ts);
      },
      "dcgain"_a, "wc"_a, "hfgain"_a, "magnitude"_a = 1.0, "order"_a = 1, "Ts"_a = 0.0,
      nb::call_guard<nb::gil_scoped_release>(),
      "MATLAB makeweight: a weight with |W(0)| = dcgain, |W(j wc)| = magnitude and |W(j inf)| "
      "= hfgain, order n (the n-th power of the first-order form); Ts > 0: Tustin prewarped at "
      "wc. Raises InvalidArgument when the gains do not cross magnitude, wc <= 0 or order < 1.");
  m.def("weight_gain", &weight_gain, "gain"_a, "channels"_a = 1,
        "A static weight gain * I of size `channels`.");
  m.def("weight_tf", &weight_tf, "num"_a, "den"_a, "Ts"_a = 0.0,
        "A weight num(s)/den(s) (descending powers); raises InvalidArgument when improper.");
  m.def(
      "augw",
      [](const StateSpace& G, const OptionalModel& W1, const OptionalModel& W2,
         const OptionalModel& W3, std::vector<Eigen::Index> disturbance_inputs,
         double sensor_noise) {
        return augw(G, W1, W2, W3, augw_options(std::move(disturbance_inputs), sensor_noise));
      },
      "G"_a, "W1"_a = nb::none(), "W2"_a = nb::none(), "W3"_a = nb::none(),
      "disturbance_inputs"_a = std::vector<Eigen::Index>(), "sensor_noise"_a = 0.0,
      nb::call_guard<nb::gil_scoped_release>(),
      "Generalized plant for mixed sensitivity (python-control augw(G, w1, w2, w3): W1 weighs "
      "e or y, W2 the controls, W3 y; None: no such output). Tracking form (G without "
      "disturbance inputs): z = [W1 e; W2 u; W3 y], measured e = r - y. Disturbance form (G's "
      "input group 'disturbance' or disturbance_inputs, 0-based): w = d, z = [W1 y; W2 u; W3 y], "
      "measured +y. sensor_noise > 0 adds one noise input per output. P has inputs [w; u], "
      "outputs [z; measured]. Raises InvalidArgument naming the weight with a wrong size.");

  nb::class_<HinfResult>(m, "HinfResult", "An H-infinity controller u = K y (MATLAB's sign).")
      .def_ro("K", &HinfResult::K)
      .def_ro("gamma", &HinfResult::gamma, "closed-loop norm achieved on the (shifted) plant")
      .def_ro("closed_loop_hinf", &HinfResult::closed_loop_hinf,
              "||Fl(P, K)||inf on the unshifted P, independently computed (None if it could not)")
      .def_ro("closed_loop_poles", &HinfResult::closed_loop_poles)
      .def_ro("shift_used", &HinfResult::shift_used)
      .def_ro("iterations", &HinfResult::iterations)
      .def_ro("warnings", &HinfResult::warnings);
  m.def(
      "hinfsyn",
      [](const StateSpace& P, Eigen::Index nmeas, Eigen::Index ncon, double gamma_tol,
         double gamma_min, double gamma_max, double shift, double gamma) {
        return hinfsyn(P, nmeas, ncon, hinf_options(gamma_tol, gamma_min, gamma_max, shift, gamma));
      },
      "P"_a, "nmeas"_a, "ncon"_a, "gamma_tol"_a = 1e-3, "gamma_min"_a = 0.0, "gamma_max"_a = 0.0,
      "shift"_a = -1.0, "gamma"_a = 0.0, nb::call_guard<nb::gil_scoped_release>(),
      "H-infinity synthesis (Glover & Doyle 1988; SLICOT SB10FD at each gamma of a bisection to "
      "relative width gamma_tol): P has inputs [w; u] (the last ncon are u) and outputs [z; y] "
      "(the last nmeas are y). Rigid-body modes are handled by a shift (-1: automatic, 0: none). "
      "A discrete P (dt > 0) is solved by SLICOT SB10DD. gamma > 0: the suboptimal central "
      "controller at that level alone, no bisection (MATLAB hinfsyn(P, nmeas, ncon, gamma)). "
      "Raises InvalidArgument naming the failed assumption in plain words; NumericalError when "
      "no gamma in the bracket (or the fixed gamma) is achievable or K does not stabilize P.");
  m.def(
      "mixsyn",
      [](const StateSpace& G, const OptionalModel& W1, const OptionalModel& W2,
         const OptionalModel& W3, std::vector<Eigen::Index> disturbance_inputs, double sensor_noise,
         double gamma_tol) {
        return mixsyn(G, W1, W2, W3, augw_options(std::move(disturbance_inputs), sensor_noise),
                      hinf_options(gamma_tol, 0.0, 0.0, -1.0));
      },
      "G"_a, "W1"_a = nb::none(), "W2"_a = nb::none(), "W3"_a = nb::none(),
      "disturbance_inputs"_a = std::vector<Eigen::Index>(), "sensor_noise"_a = 0.0,
      "gamma_tol"_a = 1e-3, nb::call_guard<nb::gil_scoped_release>(),
      "hinfsyn(augw(G, W1, W2, W3, ...), nmeas = ny(G), ncon = G's control inputs).");

  m.def("diagonal_weight", &diagonal_weight, "weights"_a, nb::call_guard<nb::gil_scoped_release>(),
        "A block-diagonal weight from SISO weights, one per channel (MATLAB append).");
  nb::class_<ClosedLoop>(m, "ClosedLoop", "A controller closed around a plant.")
      .def_ro("sys", &ClosedLoop::sys, "all plant inputs -> all plant outputs, [plant; K] states")
      .def_ro("poles", &ClosedLoop::poles)
      .def_ro("stable", &ClosedLoop::stable)
      .def_ro("worst_pole_margin", &ClosedLoop::worst_pole_margin);
  m.def("close_loop", &close_loop, "plant"_a, "controller"_a, "control_inputs"_a,
        "measured_outputs"_a, nb::call_guard<nb::gil_scoped_release>(),
        "Closes `controller` (measurements -> controls) around `plant`: plant inputs "
        "control_inputs (0-based) receive v + K(y), y = plant outputs measured_outputs. "
        "Stability is reported, not required. Raises InvalidArgument on sizes or indices.");
}

}  // namespace quell::python
