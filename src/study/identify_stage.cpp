// The identification stage of a study: the records handled (quell::measured_experiments),
// identified by subspace identification (N4SID: Van Overschee & De Moor, Automatica 30, 1994;
// MOESP: Verhaegen & Dewilde, Int. J. Control 56, 1992) or ERA (Juang & Pappa, J. Guidance 8,
// 1985) at one order and over the orders of a stabilization diagram (Peeters & De Roeck, J. Dyn.
// Sys. Meas. Control 123, 2001), and correlated with the case model at the sensors (MAC: Allemang &
// Brown, 1st IMAC, 1982; the identified-vs-analytical comparison of Ewins, Modal Testing, 2nd ed.,
// §7.2).
#include "quell/study/identify_stage.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/identification/era.hpp"
#include "quell/identification/frequency_response_table.hpp"
#include "quell/identification/vector_fitting.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/time_series_file.hpp"
#include "quell/modal/modal_assurance.hpp"
#include "quell/signal/welch.hpp"

namespace quell::study {
namespace {

using Index = Eigen::Index;

// A model mode counts as seen by the sensors when its shape there is at least this fraction of
// the largest compared mode's (below it, e.g. an out-of-plane mode at in-plane sensors, the shape
// is rounding noise and its MAC meaningless).
constexpr double kSeenShape = 1e-6;

// The position of `name` among `names`, or InvalidArgument "FIELD: 'X' is not WHAT (...)".
Index position(const std::vector<std::string>& names, const std::string& name,
               const std::string& field, const std::string& what) {
  const auto it = std::find(names.begin(), names.end(), name);
  require(it != names.end(), "{}: '{}' is not {} (they are: {})", field, name, what,
          fmt::join(names, ", "));
  return Index(it - names.begin());
}

// The DOFs of the case model's outputs the records' outputs measure.
std::vector<std::string> sensor_dofs(const IdentifySpec& spec, const StudyModel& model) {
  const std::vector<std::string>& names =
      spec.model_outputs.empty() ? spec.outputs : spec.model_outputs;
  require(names.size() == spec.outputs.size(),
          "identify.model_outputs: expected one model output per record output ({}), got {}",
          spec.outputs.size(), names.size());
  std::vector<std::string> outputs, dofs;
  for (const OutputSpec& o : model.specs.outputs) outputs.push_back(o.name);
  for (const std::string& name : names)
    dofs.push_back(model.specs
                       .outputs[std::size_t(position(outputs, name, "identify.model_outputs",
                                                     "an output of the model"))]
                       .dof);
  return dofs;
}

// The case model's flexible modes below the Nyquist frequency with a shape at the sensors.
void model_modes(const IdentifySpec& spec, const StudyModel& model, const ModelSpec& model_spec,
                 StudyIdentification& r) {
  const ModalModel& modes = model.modes;
  const std::vector<std::string> dofs = sensor_dofs(spec, model);
  Matrix shapes(Index(dofs.size()), modes.modes());
  for (std::size_t i = 0; i < dofs.size(); ++i) shapes.row(Index(i)) = modes.row(dofs[i]);
  const Vector zeta = modal_damping(model_spec).two_zeta_omega(modes.omega()).array() /
                      (2.0 * modes.omega().array());
  const Vector f_hz = modes.frequencies_hz();
  const double nyquist_hz = 0.5 / r.Ts;
  double largest = 0.0;
  for (Index k = modes.rigid_modes(); k < modes.modes(); ++k)
    largest = std::max(largest, shapes.col(k).norm());
  std::vector<Index> kept;
  for (Index k = modes.rigid_modes(); k < modes.modes(); ++k)
    if (f_hz(k) < nyquist_hz && shapes.col(k).norm() > kSeenShape * largest) kept.push_back(k);
  r.model_modes = kept;
  r.model_frequencies_hz.resize(Index(kept.size()));
  r.model_damping.resize(Index(kept.size()));
  r.model_shapes.resize(shapes.rows(), Index(kept.size()));
  for (std::size_t j = 0; j < kept.size(); ++j) {
    r.model_frequencies_hz(Index(j)) = f_hz(kept[j]);
    r.model_damping(Index(j)) = zeta(kept[j]);
    r.model_shapes.col(Index(j)) = shapes.col(kept[j]);
  }
}

// MAC of every identified mode with every compared model mode (0 where a shape is zero: the
// sensors miss that mode), and each identified mode's nearest model mode in frequency.
void correlate(StudyIdentification& r) {
  const Index n = Index(r.modes.size()), m = Index(r.model_modes.size());
  r.mac = Matrix::Zero(n, m);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < m; ++j) {
      const ComplexVector& a = r.modes[std::size_t(i)].shape;
      if (a.norm() > 0.0)
        r.mac(i, j) = modal_assurance(ComplexMatrix(a),
                                      ComplexMatrix(r.model_shapes.col(j).cast<Complex>()))(0, 0);
    }
  if (m == 0) return;
  for (Index i = 0; i < n; ++i) {
    Index nearest = 0;
    (r.model_frequencies_hz.array() - r.modes[std::size_t(i)].frequency_hz)
        .abs()
        .minCoeff(&nearest);
    const double f = r.model_frequencies_hz(nearest);
    r.pairs.push_back({.identified = i,
                       .model = nearest,
                       .frequency_error = (r.modes[std::size_t(i)].frequency_hz - f) / f,
                       .mac = r.mac(i, nearest)});
  }
}

// The case model's input that record input `j` (named `name`) stands for: the first the spec's
// model_input (default the model's first input), the others the model input of the same name;
// -1 when the model has none.
Index model_input_of(const IdentifySpec& spec, const StudyModel& model, std::size_t j,
                     const std::string& name) {
  const std::vector<std::string>& inputs = model.full.sys.input_names();
  if (j == 0)
    return position(inputs,
                    spec.model_input.empty() ? model.specs.inputs.front().name : spec.model_input,
                    "identify.model_input", "an input of the model");
  const auto it = std::find(inputs.begin(), inputs.end(), name);
  return it == inputs.end() ? -1 : Index(it - inputs.begin());
}

// |H| of every pair of the identified and the case model at r.f_hz (the measured ones are there
// already).
void model_responses(const IdentifySpec& spec, const StudyModel& model, StudyIdentification& r) {
  const Vector w = 2.0 * std::numbers::pi * r.f_hz;
  const StateSpace& full = model.full.sys;
  const FrequencyResponse identified = freqresp(r.identified.model, w);
  const FrequencyResponse fe = freqresp(full, w);
  const Index outputs = Index(spec.outputs.size());
  for (std::size_t pair = 0; pair < r.frf.size(); ++pair) {
    const Index j = Index(pair) / outputs, i = Index(pair) % outputs;
    FrequencyResponsePair& frf = r.frf[pair];
    const Index in = model_input_of(spec, model, std::size_t(j), frf.input);
    const Index out = position(full.output_names(),
                               spec.model_outputs.empty() ? spec.outputs[std::size_t(i)]
                                                          : spec.model_outputs[std::size_t(i)],
                               "identify.model_outputs", "an output of the model");
    frf.identified.resize(w.size());
    frf.model.resize(w.size());
    for (Index k = 0; k < w.size(); ++k) {
      frf.identified(k) = std::abs(identified.response[std::size_t(k)](i, j));
      frf.model(k) = in < 0 ? std::numeric_limits<double>::quiet_NaN()
                            : std::abs(fe.response[std::size_t(k)](out, in));
    }
  }
}

// The records' output columns, ADC counts of the sensor chain, as displacements (m).
std::vector<TimeSeries> displacements(const IdentifySpec& spec,
                                      const std::vector<TimeSeries>& records) {
  const hardware::SensorChain chain = hardware::read_sensor_chain(spec.sensor);
  std::vector<TimeSeries> converted;
  for (std::size_t e = 0; e < records.size(); ++e) {
    try {
      converted.push_back(hardware::displacement_of_counts(chain, records[e], spec.outputs));
    } catch (const InvalidArgument& error) {
      throw InvalidArgument(
          fmt::format("{}: identify.sensor {}: {}", spec.data[e], spec.sensor, error.what()));
    }
  }
  return converted;
}

// The measured |H| of every pair: H1 of the first experiment's input and output columns
// (tfestimate, MATLAB's defaults) strictly inside (0, Nyquist).
void measured_response(const IdentifySpec& spec, const MeasuredExperiments& data,
                       StudyIdentification& r) {
  const double fs = 1.0 / data.Ts;
  std::vector<Index> inside;
  for (Index j = 0; j < data.u[0].cols(); ++j)
    for (Index i = 0; i < data.y[0].cols(); ++i) {
      const TransferEstimate h1 = tfestimate(data.u[0].col(j), data.y[0].col(i), {.fs = fs});
      if (inside.empty()) {
        for (Index k = 0; k < h1.f.size(); ++k)
          if (h1.f(k) > 0.0 && h1.f(k) < 0.5 * fs) inside.push_back(k);
        r.f_hz = h1.f(inside);
      }
      r.frf.push_back({.input = spec.inputs[std::size_t(j)],
                       .output = spec.outputs[std::size_t(i)],
                       .measured = h1.h(inside).cwiseAbs()});
    }
}

// n4sid or MOESP of the records at the order, and the diagram over the orders.
StudyIdentification subspace_identification(const IdentifySpec& spec,
                                            const MeasuredExperiments& data) {
  const SubspaceMethod method =
      spec.method == IdentifySpec::Method::moesp ? SubspaceMethod::moesp : SubspaceMethod::n4sid;
  Index samples = 0;
  for (const Matrix& y : data.y) samples += y.rows();
  IdentifiedModel identified =
      n4sid(data.u, data.y, data.Ts,
            {.method = method, .order = spec.order, .block_rows = spec.block_rows});
  std::vector<IdentifiedMode> modes = modal_parameters(identified.model);
  StudyIdentification r{
      .Ts = data.Ts,
      .samples = samples,
      .identified = std::move(identified),
      .diagram = stabilization_diagram(data.u, data.y, data.Ts, spec.min_order, spec.max_order,
                                       {.method = method, .block_rows = spec.block_rows}),
      .modes = std::move(modes)};
  measured_response(spec, data, r);
  return r;
}

// Vector fitting of the table up to the Nyquist frequency (a discrete model at Ts = 1/fs, so
// that the modes follow as from the sampled records), no stabilization diagram; the measured |H|
// is the table's first output.
StudyIdentification fitted_identification(const IdentifySpec& spec) {
  const MeasuredFrequencyResponse frf = frequency_response_table(
      read_csv(spec.frf, "f"), spec.outputs, 0.0, 0.5 * spec.fs, "identify.outputs", spec.frf);
  const VectorFittingResult fit =
      vector_fitting(frf.w, frf.response, {.order = spec.order, .Ts = 1.0 / spec.fs});
  std::vector<IdentifiedMode> modes = modal_parameters(fit.model);
  StudyIdentification r{
      .Ts = 1.0 / spec.fs,
      .samples = frf.w.size(),
      .identified = {.model = fit.model, .singular_values = Vector(), .order = spec.order},
      .diagram = {},
      .modes = std::move(modes)};
  r.f_hz = frf.w / (2.0 * std::numbers::pi);
  for (std::size_t i = 0; i < spec.outputs.size(); ++i) {
    Vector measured(frf.w.size());
    for (Index k = 0; k < frf.w.size(); ++k)
      measured(k) = std::abs(frf.response[std::size_t(k)](Index(i)));
    r.frf.push_back({.input = "input", .output = spec.outputs[i], .measured = std::move(measured)});
  }
  return r;
}

// The eigensystem realization of the record's outputs (an impulse response of one input, or a
// free decay), order as given or ERA's automatic one, and the diagram over the orders from one
// SVD; the measured |H| of each output is the discrete Fourier transform Σ h_k e^{−jωkTs} of its
// Markov parameters on the tfestimate-like grid of 256 frequencies strictly inside (0, Nyquist).
StudyIdentification realized_identification(const IdentifySpec& spec) {
  const std::string& path = spec.data.front();
  const TimeSeries record = read_time_series(path);
  require(record.is_uniform(), "{}: expected uniform samples (at least 2)", path);
  const double Ts = record.sample_time();
  const std::vector<Matrix> markov = markov_parameters(
      named_columns(record, spec.outputs, "identify.outputs", path), 1, spec.free_decay);
  EraResult realized = era(markov, Ts, {.order = spec.order});
  std::vector<IdentifiedMode> modes = modal_parameters(realized.model);
  StudyIdentification r{
      .Ts = Ts,
      .samples = record.samples(),
      .identified = {.model = std::move(realized.model),
                     .singular_values = std::move(realized.singular_values),
                     .order = realized.order},
      .diagram = era_stabilization_diagram(markov, Ts, spec.min_order, spec.max_order),
      .modes = std::move(modes)};
  constexpr Index kGrid = 256;
  r.f_hz = Vector::LinSpaced(kGrid + 2, 0.0, 0.5 / Ts).segment(1, kGrid);
  for (std::size_t i = 0; i < spec.outputs.size(); ++i) {
    Vector measured(kGrid);
    for (Index f = 0; f < kGrid; ++f) {
      Complex h = 0.0;
      for (std::size_t k = 0; k < markov.size(); ++k)
        h += markov[k](Index(i), 0) *
             std::polar(1.0, -2.0 * std::numbers::pi * r.f_hz(f) * Ts * double(k));
      measured(f) = std::abs(h);
    }
    r.frf.push_back({.input = "input", .output = spec.outputs[i], .measured = std::move(measured)});
  }
  return r;
}

}  // namespace

StudyIdentification identify_stage(const IdentifySpec& spec, const StudyModel& model,
                                   const ModelSpec& model_spec) {
  StudyIdentification r = [&] {
    if (spec.method == IdentifySpec::Method::vf) return fitted_identification(spec);
    if (spec.method == IdentifySpec::Method::era) return realized_identification(spec);
    std::vector<TimeSeries> records;
    for (const std::string& path : spec.data) records.push_back(read_time_series(path));
    if (!spec.sensor.empty()) records = displacements(spec, records);
    return subspace_identification(spec, measured_experiments(records, spec.data,
                                                              {.inputs = spec.inputs,
                                                               .outputs = spec.outputs,
                                                               .inputs_field = "identify.inputs",
                                                               .outputs_field = "identify.outputs"},
                                                              spec.handling));
  }();
  model_modes(spec, model, model_spec, r);
  correlate(r);
  model_responses(spec, model, r);
  return r;
}

}  // namespace quell::study
