// System identification (include/quell/identification/): subspace identification from input and
// output records (n4sid.hpp: N4SID and MOESP through SLICOT IB01AD/IB01BD), the eigensystem
// realization algorithm from Markov parameters (era.hpp, Juang & Pappa 1985), the modal
// parameters of an identified model (modal_parameters.hpp), the stabilization diagram over
// model orders (stabilization_diagram.hpp) and rational fits of measured frequency responses by
// vector fitting (vector_fitting.hpp, Gustavsen & Semlyen 1999), with MATLAB's names.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/complex.h>
#include <nanobind/stl/string_view.h>
#include <nanobind/stl/vector.h>

#include <string_view>
#include <vector>

#include "bindings.hpp"
#include "quell/base/error.hpp"
#include "quell/identification/era.hpp"
#include "quell/identification/modal_parameters.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/identification/stabilization_diagram.hpp"
#include "quell/identification/vector_fitting.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

SubspaceMethod parse_subspace_method(std::string_view method) {
  if (method == "n4sid") return SubspaceMethod::n4sid;
  if (method == "moesp") return SubspaceMethod::moesp;
  throw InvalidArgument(fmt::format("n4sid: method must be 'n4sid' or 'moesp', got '{}'", method));
}

N4sidOptions n4sid_options(std::string_view method, Eigen::Index order, Eigen::Index block_rows) {
  return {.method = parse_subspace_method(method), .order = order, .block_rows = block_rows};
}

void bind_subspace(nb::module_& m) {
  nb::class_<IdentifiedModel>(m, "IdentifiedModel", "A model identified from records.")
      .def_ro("model", &IdentifiedModel::model, "discrete, sample time Ts")
      .def_ro("singular_values", &IdentifiedModel::singular_values,
              "descending: the gap after the order shows it")
      .def_ro("order", &IdentifiedModel::order);
  m.def(
      "n4sid",
      [](const Matrix& u, const Matrix& y, double Ts, Eigen::Index order, std::string_view method,
         Eigen::Index block_rows) {
        const N4sidOptions options = n4sid_options(method, order, block_rows);
        return without_gil([&] { return n4sid(u, y, Ts, options); });
      },
      "u"_a, "y"_a, "Ts"_a, "order"_a = 0, "method"_a = "n4sid", "block_rows"_a = 0,
      "MATLAB n4sid: a discrete model x[k+1] = A x + B u, y = C x + D u of `order` states "
      "(0: at the largest logarithmic gap of the singular values) from u (samples x inputs) and "
      "y (samples x outputs) at Ts; method 'n4sid' or 'moesp'. Raises InvalidArgument for "
      "records of different lengths, non-finite samples, an input that is not persistently "
      "exciting or an order larger than the data allow.");

  m.def(
      "n4sid",
      [](const std::vector<Matrix>& u, const std::vector<Matrix>& y, double Ts, Eigen::Index order,
         std::string_view method, Eigen::Index block_rows) {
        const N4sidOptions options = n4sid_options(method, order, block_rows);
        return without_gil([&] { return n4sid(u, y, Ts, options); });
      },
      "u"_a, "y"_a, "Ts"_a, "order"_a = 0, "method"_a = "n4sid", "block_rows"_a = 0,
      "n4sid of several experiments (lists of records, not connected in time; SLICOT IB01AD's "
      "sequential batches): one model of them all.");

  nb::class_<EraResult>(m, "EraResult", "A balanced realization of Markov parameters.")
      .def_ro("model", &EraResult::model)
      .def_ro("singular_values", &EraResult::singular_values)
      .def_ro("order", &EraResult::order)
      .def_ro("rows", &EraResult::rows, "block rows of the Hankel matrix");
  m.def(
      "era",
      [](const std::vector<Matrix>& markov, double Ts, Eigen::Index order, double rtol,
         Eigen::Index rows) {
        return without_gil(
            [&] { return era(markov, Ts, {.order = order, .rtol = rtol, .rows = rows}); });
      },
      "markov"_a, "Ts"_a, "order"_a = 0, "rtol"_a = 1e-8, "rows"_a = 0,
      "The eigensystem realization algorithm: a discrete model from the Markov parameters h0, "
      "h1, ... (each outputs x inputs: the impulse response samples, or a free decay), of "
      "`order` states (0: every singular value above rtol * sigma_1).");
}

void bind_modes(nb::module_& m) {
  nb::class_<IdentifiedMode>(m, "IdentifiedMode", "A mode of an identified discrete model.")
      .def_ro("z", &IdentifiedMode::z, "the discrete pole, Im z > 0")
      .def_ro("s", &IdentifiedMode::s, "ln(z)/Ts, rad/s")
      .def_ro("frequency", &IdentifiedMode::frequency, "natural frequency |s|, rad/s")
      .def_ro("frequency_hz", &IdentifiedMode::frequency_hz)
      .def_ro("damping", &IdentifiedMode::damping, "-Re(s)/|s|; negative for a growing mode")
      .def_ro("shape", &IdentifiedMode::shape, "C v at the outputs, its largest entry 1");
  m.def("modal_parameters", &modal_parameters, "model"_a, nb::call_guard<nb::gil_scoped_release>(),
        "The oscillatory modes of a discrete model (one per complex pair), ascending frequency.");

  nb::class_<StabilizationPole>(m, "StabilizationPole", "A pole at one order of the diagram.")
      .def_ro("mode", &StabilizationPole::mode)
      .def_ro("stable_frequency", &StabilizationPole::stable_frequency)
      .def_ro("stable_damping", &StabilizationPole::stable_damping)
      .def_ro("stable_shape", &StabilizationPole::stable_shape)
      .def_prop_ro("stable", &StabilizationPole::stable);
  nb::class_<StabilizationOrder>(m, "StabilizationOrder", "The poles of the model of one order.")
      .def_ro("order", &StabilizationOrder::order)
      .def_ro("poles", &StabilizationOrder::poles);
  nb::class_<SelectedMode>(m, "SelectedMode", "A mode stable over most orders.")
      .def_ro("mode", &SelectedMode::mode)
      .def_ro("stable_orders", &SelectedMode::stable_orders);
  nb::class_<StabilizationDiagram>(m, "StabilizationDiagram",
                                   "Poles over model orders and the modes selected from them.")
      .def_ro("block_rows", &StabilizationDiagram::block_rows)
      .def_ro("orders", &StabilizationDiagram::orders)
      .def_ro("selected", &StabilizationDiagram::selected);
  m.def(
      "stabilization_diagram",
      [](const Matrix& u, const Matrix& y, double Ts, Eigen::Index min_order,
         Eigen::Index max_order, std::string_view method) {
        const N4sidOptions options = n4sid_options(method, 0, 0);
        return without_gil(
            [&] { return stabilization_diagram(u, y, Ts, min_order, max_order, options); });
      },
      "u"_a, "y"_a, "Ts"_a, "min_order"_a, "max_order"_a, "method"_a = "n4sid",
      "Models of every order min_order..max_order (the same block rows), each pole marked "
      "stable in frequency (1 %), damping (5 %) and shape (MAC 0.98) against the previous "
      "order; the modes stable at more than half the orders are selected.");
  m.def(
      "era_stabilization_diagram",
      [](const std::vector<Matrix>& markov, double Ts, Eigen::Index min_order,
         Eigen::Index max_order, Eigen::Index rows) {
        return without_gil(
            [&] { return era_stabilization_diagram(markov, Ts, min_order, max_order, rows); });
      },
      "markov"_a, "Ts"_a, "min_order"_a, "max_order"_a, "rows"_a = 0,
      "The same diagram over the eigensystem realizations of orders min_order..max_order of the "
      "Markov parameters (one SVD of the Hankel matrix; quell era --orders).");
}

VectorFittingWeight parse_weight(std::string_view weight) {
  if (weight == "uniform") return VectorFittingWeight::uniform;
  if (weight == "relative") return VectorFittingWeight::inverse_magnitude;
  throw InvalidArgument(
      fmt::format("vector_fitting: weight must be 'uniform' or 'relative', got '{}'", weight));
}

void bind_vector_fitting(nb::module_& m) {
  nb::class_<VectorFittingResult>(m, "VectorFittingResult", "A rational fit of an FRF.")
      .def_ro("model", &VectorFittingResult::model, "N states per input, block diagonal")
      .def_ro("poles", &VectorFittingResult::poles, "the N common poles, stable")
      .def_ro("rms_error", &VectorFittingResult::rms_error)
      .def_ro("relative_error", &VectorFittingResult::relative_error)
      .def_ro("iterations", &VectorFittingResult::iterations)
      .def_ro("converged", &VectorFittingResult::converged);
  m.def(
      "_vector_fitting",
      [](const Vector& w, const std::vector<ComplexMatrix>& response, Eigen::Index order, double Ts,
         bool feedthrough, std::string_view weight, int max_iterations) {
        const VectorFittingOptions options{.order = order,
                                           .Ts = Ts,
                                           .feedthrough = feedthrough,
                                           .max_iterations = max_iterations,
                                           .weight = parse_weight(weight)};
        return without_gil([&] { return vector_fitting(w, response, options); });
      },
      "w"_a, "response"_a, "order"_a, "Ts"_a = 0.0, "feedthrough"_a = true, "weight"_a = "uniform",
      "max_iterations"_a = 50,
      "Vector fitting of the responses (one p x m matrix per frequency w, rad/s).");
}

}  // namespace

void bind_identification(nb::module_& m) {
  bind_subspace(m);
  bind_vector_fitting(m);
  bind_modes(m);
}

}  // namespace quell::python
