// The disturbance and the vibration evaluation of `quell run`: thesis section 2.2 (harmonic and
// random displacement transmissibility, eqs. 2-6/2-7, Table 2.3) applied to the loop open vs
// closed; the random estimate is the H1 estimate of Welch's spectra (MATLAB tfestimate), the
// output PSD Welch's (MATLAB pwelch defaults, as the thesis's Appendix F).
#include "run_vibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/json_value.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/signal/rms.hpp"
#include "quell/signal/welch.hpp"
#include "quell/vibration/excitation.hpp"
#include "quell/vibration/iso8608.hpp"
#include "quell/vibration/transmissibility.hpp"
#include "quell/vibration/transmissibility_peaks.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Index = Eigen::Index;
using Signal = DisturbanceCase::Signal;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Loop resonances closer than this (relative) to a grid point are not added to the grid.
constexpr double kGridMerge = 1e-9;

// The generator's own samples (one channel, t_k = k·step).
TimeSeries generator_samples(const DisturbanceCase& d, double step) {
  const SampleGrid grid{.fs = 1.0 / step, .duration = d.duration, .name = d.input};
  switch (d.signal) {
    case Signal::uniform:
      return uniform_noise(d.amplitude, grid, d.seed);
    case Signal::gaussian:
      return gaussian_noise(d.amplitude, grid, d.seed);
    case Signal::sine:
      return sine(d.amplitude, d.frequency, grid);
    case Signal::stepped:
      return stepped_sine(d.amplitude, d.frequencies, d.dwell, grid);
    case Signal::swept:
      return swept_sine(d.amplitude, d.f0, d.f1, d.law, grid);
    case Signal::iso8608:
      return iso8608_profile({.road_class = d.road_class, .speed = d.speed}, grid, d.seed);
    case Signal::csv:
      break;
  }
  const TimeSeries file = read_csv(d.file);
  const Index column = d.column.empty() ? 0 : file.channel(d.column);
  return TimeSeries(file.t(), file.values().col(column), std::vector<std::string>{d.input});
}

}  // namespace

TimeSeries disturbance_series(const DisturbanceCase& d) {
  const TimeSeries source = generator_samples(d, d.hold.value_or(d.dt));
  const Index samples = Index(std::llround(d.duration / d.dt)) + 1;
  const Vector t = Vector::LinSpaced(samples, 0.0, d.dt * double(samples - 1));
  Matrix values(samples, 1);
  Index j = 0;  // the last source sample at or before t_k (held)
  for (Index k = 0; k < samples; ++k) {
    while (j + 1 < source.samples() && source.t()(j + 1) <= t(k) * (1.0 + 1e-12) + 1e-15) ++j;
    values(k, 0) = source.t()(0) <= t(k) + 1e-15 ? source.values()(j, 0) : 0.0;
  }
  return TimeSeries(t, values, std::vector<std::string>{d.input});
}

DisturbanceInfo disturbance_info(const std::optional<DisturbanceCase>& d, const PlantSpecs& specs,
                                 const std::string& input, const std::string& output) {
  DisturbanceInfo info;
  for (const InputSpec& in : specs.inputs)
    if (in.name == input) info.base_input = in.kind == InputKind::base_acceleration;
  for (const OutputSpec& out : specs.outputs)
    if (out.name == output) info.relative_output = out.frame == OutputFrame::relative;
  if (!d || d->signal == Signal::sine || d->signal == Signal::stepped) return info;
  const double nyquist = 0.5 / d->hold.value_or(d->dt);
  info.band_hz = d->signal == Signal::swept ? std::min(nyquist, std::max(d->f0, d->f1)) : nyquist;
  return info;
}

Vector evaluation_frequencies(const VibrationCase& v, const ModalModel& modes) {
  const double highest = modes.frequencies_hz().maxCoeff();
  const double fmax = v.fmax.value_or(std::max(1.5 * highest, 10.0 * v.fmin));
  require(fmax > v.fmin, "vibration.fmax: {} Hz must be larger than fmin {} Hz", fmax, v.fmin);
  return logspace_hz(v.fmin, fmax, v.points);
}

namespace {

// The grid plus the natural frequencies of the loops' lightly damped poles inside it, so that
// the peaks of a lightly damped curve are on the grid (the half-power width 2ζω is far below
// any log spacing at ζ = 5e-5).
Vector resonance_grid(const Vector& f, const std::vector<const ComplexVector*>& loop_poles) {
  std::vector<double> grid(f.data(), f.data() + f.size());
  for (const ComplexVector* poles : loop_poles) {
    for (const Complex& pole : *poles) {
      const double fn = std::abs(pole) / kTwoPi;
      if (pole.imag() > 0.0 && fn > f(0) && fn < f(f.size() - 1)) grid.push_back(fn);
    }
  }
  std::sort(grid.begin(), grid.end());
  std::vector<double> merged;
  for (const double x : grid)
    if (merged.empty() || x > merged.back() * (1.0 + kGridMerge)) merged.push_back(x);
  return Eigen::Map<const Vector>(merged.data(), Index(merged.size()));
}

// |G_yd(j2πf)| of the loop's first output and disturbance, times (2πf)² for a base input.
Vector harmonic_curve(const StateSpace& loop, const Vector& f, bool base_input) {
  const FrequencyResponse r = freqresp(subsystem(loop, {0}, std::vector<Index>{0}), kTwoPi * f);
  Vector magnitude(f.size());
  for (Index i = 0; i < f.size(); ++i)
    magnitude(i) = std::abs(r.response[std::size_t(i)](0, 0)) *
                   (base_input ? std::pow(kTwoPi * f(i), 2) : 1.0);
  return magnitude;
}

json peaks_json(const std::vector<TransmissibilityPeak>& peaks) {
  json list = json::array();
  for (const TransmissibilityPeak& p : peaks)
    list.push_back({{"f_hz", json_number(p.f_hz)},
                    {"magnitude", json_number(p.magnitude)},
                    {"db", json_number(p.db)}});
  return list;
}

Vector decibels(const Vector& magnitude) { return 20.0 * magnitude.array().log10(); }

// The indices of the frequencies f inside [lo, hi].
std::vector<Index> inside(const Vector& f, double lo, double hi) {
  std::vector<Index> keep;
  for (Index i = 0; i < f.size(); ++i)
    if (f(i) >= lo && f(i) <= hi) keep.push_back(i);
  return keep;
}

Vector picked(const Vector& v, const std::vector<Index>& keep) {
  Vector out(Index(keep.size()));
  for (std::size_t k = 0; k < keep.size(); ++k) out(Index(k)) = v(keep[k]);
  return out;
}

const Matrix& response_of(const LoopCase& c) { return c.response.response.y; }

// The random estimate (H1, × ω² for a base input) open and closed, inside [fmin, band].
json random_estimate(const ControlLoops& l, const TimeSeries& d, const DisturbanceInfo& info,
                     const VibrationCase& v, const fs::path& dir, Figures& figures,
                     const std::string& quantity) {
  const WelchOptions options{.fs = 1.0 / d.sample_time()};
  const RandomTransmissibility open =
      random_transmissibility(d.values().col(0), response_of(l.loops.full_open).col(0), options);
  const RandomTransmissibility closed =
      random_transmissibility(d.values().col(0), response_of(l.loops.full_closed).col(0), options);
  const std::vector<Index> keep = inside(open.f_hz, v.fmin, *info.band_hz);
  const Vector f = picked(open.f_hz, keep);
  const Vector w2 =
      info.base_input ? Vector((kTwoPi * f).array().square()) : Vector::Ones(f.size());
  const Vector h_open = picked(open.h1, keep).cwiseProduct(w2);
  const Vector h_closed = picked(closed.h1, keep).cwiseProduct(w2);
  const TransmissibilityPeakOptions peak_options{.min_prominence_db = v.min_prominence_db,
                                                 .max_peaks = v.max_peaks};
  line_figure(f, {{"open loop (FOL)", decibels(h_open)}, {"closed loop (FCL)", decibels(h_closed)}},
              {.x = "f [Hz]", .y = quantity + " (H1 estimate) [dB]", .log_x = true},
              dir / "random.csv", dir / "random.svg");
  figures.push_back({"random.svg",
                     fmt::format("random {} estimated from the disturbance run (H1, Welch), up "
                                 "to {:.4g} Hz",
                                 quantity, *info.band_hz),
                     "vibration"});
  return {{"band_hz", json_number(*info.band_hz)},
          {"open", peaks_json(curve_peaks(f, h_open, peak_options))},
          {"closed", peaks_json(curve_peaks(f, h_closed, peak_options))}};
}

// The PSD of the output open and closed (Welch, MATLAB pwelch's defaults) inside [fmin, fmax].
void output_psd(const ControlLoops& l, const TimeSeries& d, const Vector& f_hz, const fs::path& dir,
                Figures& figures) {
  Matrix both(d.samples(), 2);
  both << response_of(l.loops.full_open).col(0), response_of(l.loops.full_closed).col(0);
  const Spectrum psd = welch(both, {.fs = 1.0 / d.sample_time()});
  const std::vector<Index> keep = inside(psd.f, f_hz(0), f_hz(f_hz.size() - 1));
  line_figure(
      picked(psd.f, keep),
      {{"open loop (FOL)", picked(psd.psd.col(0), keep)},
       {"closed loop (FCL)", picked(psd.psd.col(1), keep)}},
      {.x = "f [Hz]", .y = "PSD of " + l.output + " [unit²/Hz]", .log_x = true, .log_y = true},
      dir / "psd.csv", dir / "psd.svg");
  figures.push_back(
      {"psd.svg", fmt::format("PSD of {} (Welch), open vs closed loop", l.output), "vibration"});
}

}  // namespace

json vibration_stage(const ControlLoops& l, const TimeSeries& d, const DisturbanceInfo& info,
                     const VibrationCase& v, const Vector& f_hz, const fs::path& dir,
                     Figures& figures) {
  const StateSpace& open = l.loops.full_open.analysis.disturbance_loop;
  const StateSpace& closed = l.loops.full_closed.analysis.disturbance_loop;
  const std::string quantity = !info.base_input       ? "disturbance-to-output gain"
                               : info.relative_output ? "relative displacement transmissibility"
                                                      : "displacement transmissibility";
  const TransmissibilityPeakOptions peak_options{.min_prominence_db = v.min_prominence_db,
                                                 .max_peaks = v.max_peaks};
  const Vector f = resonance_grid(
      f_hz, {&l.loops.full_open.analysis.poles, &l.loops.full_closed.analysis.poles});
  const Vector h_open = harmonic_curve(open, f, info.base_input);
  const Vector h_closed = harmonic_curve(closed, f, info.base_input);
  json r{{"quantity", quantity},
         {"input", l.input},
         {"output", l.output},
         {"harmonic_peaks",
          {{"open", peaks_json(curve_peaks(f, h_open, peak_options))},
           {"closed", peaks_json(curve_peaks(f, h_closed, peak_options))}}}};
  line_figure(f, {{"open loop (FOL)", decibels(h_open)}, {"closed loop (FCL)", decibels(h_closed)}},
              {.x = "f [Hz]", .y = quantity + " [dB]", .log_x = true}, dir / "harmonic.csv",
              dir / "harmonic.svg");
  figures.push_back(
      {"harmonic.svg",
       fmt::format("harmonic {}, {} → {}, open vs closed loop", quantity, l.input, l.output),
       "vibration"});
  if (response_of(l.loops.full_open).rows() != d.samples() ||
      response_of(l.loops.full_closed).rows() != d.samples())
    return r;  // a loop that was not simulated (unstable)
  if (info.band_hz && *info.band_hz > v.fmin)
    r["random_peaks"] = random_estimate(l, d, info, v, dir, figures, quantity);
  output_psd(l, d, f_hz, dir, figures);
  r["rms_open"] = json_number(rms(response_of(l.loops.full_open).col(0)));
  r["rms_closed"] = json_number(rms(response_of(l.loops.full_closed).col(0)));
  return r;
}

}  // namespace quell::cli
