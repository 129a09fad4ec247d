// The design functions and matrix equations of the control toolbox (issue 18): place
// (include/quell/control/place.hpp, SLICOT SB01BD), h2syn (h2syn.hpp, SLICOT SB10HD/SB10ED), the
// Lyapunov, Sylvester and generalized Lyapunov equations (linalg/lyap.hpp SB03MD, sylvester.hpp
// SB04MD/SB04QD, generalized_lyap.hpp SG03AD), and balanced reduction of unstable plants
// (reduction/unstable_balred.hpp, TB01KD) and with frequency weights (weighted_balred.hpp, AB09ID).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/string_view.h>
#include <nanobind/stl/vector.h>

#include <optional>
#include <string_view>

#include "bindings.hpp"
#include "quell/control/h2syn.hpp"
#include "quell/control/place.hpp"
#include "quell/linalg/generalized_lyap.hpp"
#include "quell/linalg/lyap.hpp"
#include "quell/linalg/sylvester.hpp"
#include "quell/reduction/unstable_balred.hpp"
#include "quell/reduction/weighted_balred.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

using OptionalModel = std::optional<StateSpace>;

void bind_design(nb::module_& m) {
  nb::class_<PlaceResult> place_result(
      m, "PlaceResult",
      "A pole-placement gain u = -K x; numpy.asarray gives K (python-control's place).");
  place_result.def_ro("K", &PlaceResult::K, "m x n")
      .def_ro("poles", &PlaceResult::poles, "eig(A - B K) as computed")
      .def_ro("ill_conditioned_steps", &PlaceResult::ill_conditioned_steps,
              "Schur steps where |K| exceeded 100 |A|/|B| (a sensitive placement)");
  def_array_of(place_result, "K");
  m.def("_place", &place, "sys"_a, "poles"_a, nb::call_guard<nb::gil_scoped_release>());

  nb::class_<H2Result> h2(m, "H2Result", "An H2-optimal controller u = K y (MATLAB's sign).");
  def_unpacking(h2, "K", "closed_loop_h2");
  h2.def_ro("K", &H2Result::K, "nx(P) states, P's dt")
      .def_ro("closed_loop_h2", &H2Result::closed_loop_h2,
              "||Fl(P, K)||_2 from the closed loop (MATLAB's gamma)")
      .def_ro("closed_loop_poles", &H2Result::closed_loop_poles);
  m.def("h2syn", &h2syn, "P"_a, "nmeas"_a, "ncon"_a, nb::call_guard<nb::gil_scoped_release>(),
        "H2-optimal output feedback (MATLAB/python-control h2syn; SLICOT SB10HD continuous, "
        "SB10ED discrete): P has inputs [w; u] (the last ncon) and outputs [z; y] (the last "
        "nmeas). Unpacks as K, closed_loop_h2. Raises InvalidArgument naming the failed "
        "assumption (D11 != 0, stabilizability, ranks), NumericalError when a Riccati equation "
        "has no stabilizing solution.");
}

void bind_equations(nb::module_& m) {
  nb::class_<LyapunovSolution> lyapunov(m, "LyapunovSolution",
                                        "X of a Lyapunov equation; numpy.asarray gives X.");
  lyapunov.def_ro("X", &LyapunovSolution::X)
      .def_ro("residual", &LyapunovSolution::residual, "relative residual of the equation");
  def_array_of(lyapunov, "X");
  nb::class_<SylvesterSolution> sylvester(m, "SylvesterSolution",
                                          "X of a Sylvester equation; numpy.asarray gives X.");
  sylvester.def_ro("X", &SylvesterSolution::X)
      .def_ro("residual", &SylvesterSolution::residual, "relative residual of the equation");
  def_array_of(sylvester, "X");
  // The four forms of python-control's lyap / dlyap, dispatched in quell/__init__.py.
  m.def("_lyap", nb::overload_cast<const Matrix&, const Matrix&>(&lyap), "A"_a, "Q"_a,
        nb::call_guard<nb::gil_scoped_release>());
  m.def("_dlyap", nb::overload_cast<const Matrix&, const Matrix&>(&dlyap), "A"_a, "Q"_a,
        nb::call_guard<nb::gil_scoped_release>());
  m.def("_sylvester", nb::overload_cast<const Matrix&, const Matrix&, const Matrix&>(&lyap), "A"_a,
        "B"_a, "C"_a, nb::call_guard<nb::gil_scoped_release>());
  m.def("_dsylvester", nb::overload_cast<const Matrix&, const Matrix&, const Matrix&>(&dlyap),
        "A"_a, "B"_a, "C"_a, nb::call_guard<nb::gil_scoped_release>());
  m.def("_glyap", &glyap, "A"_a, "E"_a, "Q"_a, nb::call_guard<nb::gil_scoped_release>());
  m.def("_dglyap", &dglyap, "A"_a, "E"_a, "Q"_a, nb::call_guard<nb::gil_scoped_release>());
}

void bind_unstable_reduction(nb::module_& m) {
  nb::class_<UnstableBalred>(m, "UnstableBalred",
                             "balred of a model with unstable poles: G = G_s + G_u, G_s reduced.")
      .def_ro("sys", &UnstableBalred::sys, "G_u + G_s,r")
      .def_ro("unstable", &UnstableBalred::unstable, "G_u, kept unchanged (D = 0)")
      .def_ro("stable_part", &UnstableBalred::stable_part, "G_s, with D")
      .def_prop_ro(
          "hsv", [](const UnstableBalred& r) { return r.stable.hsv; }, "HSVs of G_s, descending")
      .def_prop_ro(
          "error_bound", [](const UnstableBalred& r) { return r.stable.error_bound; },
          "2 * sum of the discarded HSVs of G_s, a bound on ||G - sys||inf");
  m.def(
      "balred_unstable",
      [](const StateSpace& sys, Eigen::Index order, std::string_view method) {
        return balred_unstable(sys, {.method = parse_balred_method(method), .order = order});
      },
      "sys"_a, "order"_a, "method"_a = "matchdc", nb::call_guard<nb::gil_scoped_release>(),
      "MATLAB balred of a continuous model with unstable poles (SLICOT TB01KD split; Re >= "
      "-1e-10 max(1, |A|) counts as unstable): order counts every state, n_u <= order <= n "
      "(InvalidArgument otherwise, naming n_u).");

  nb::class_<WeightedBalred>(m, "WeightedBalred",
                             "Frequency-weighted balanced reduction (Enns; SLICOT AB09ID).")
      .def_ro("sys", &WeightedBalred::sys)
      .def_ro("hsv", &WeightedBalred::hsv, "weighted HSVs of the stable part, descending")
      .def_ro("unstable_states", &WeightedBalred::unstable_states)
      .def_ro("warnings", &WeightedBalred::warnings);
  m.def(
      "weighted_balred",
      [](const StateSpace& sys, Eigen::Index order, const OptionalModel& input_weight,
         const OptionalModel& output_weight, std::string_view method) {
        return weighted_balred(sys, {.method = parse_balred_method(method),
                                     .order = order,
                                     .output_weight = output_weight,
                                     .input_weight = input_weight});
      },
      "sys"_a, "order"_a, "input_weight"_a = nb::none(), "output_weight"_a = nb::none(),
      "method"_a = "truncate", nb::call_guard<nb::gil_scoped_release>(),
      "The reduced model making ||V (G - Gr) W||inf small (MATLAB balred with weights): W = "
      "input_weight (nu(G) outputs), V = output_weight (ny(G) inputs), None: identity; the "
      "unstable part kept. Raises InvalidArgument for an order outside 0..n or weights that do "
      "not fit G, NumericalError with AB09ID's reason.");
}

}  // namespace

void bind_toolbox_control(nb::module_& m) {
  bind_design(m);
  bind_equations(m);
  bind_unstable_reduction(m);
}

}  // namespace quell::python
