// quell excite / quell transmissibility: base-excitation signals (white, uniform, sine, sweep,
// stepped, ISO 8608 terrain) and the displacement transmissibility of a model with a base input
// (thesis section 2.2), harmonic or from random base motion, with a peaks table as Table 2.3.
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/io/time_series_file.hpp"
#include "quell/signal/rms.hpp"
#include "quell/vibration/excitation.hpp"
#include "quell/vibration/iso8608.hpp"
#include "quell/vibration/transmissibility.hpp"
#include "quell/vibration/transmissibility_peaks.hpp"

namespace quell::cli {
namespace {

struct ExciteOptions {
  std::string kind;
  SampleGrid grid;
  std::optional<double> amplitude;
  std::uint64_t seed = default_excitation_seed;
  std::optional<double> sigma;
  std::optional<double> psd;
  double frequency = 1.0;
  double phase = 0.0;
  double f0 = 0.1;
  double f1 = 100.0;
  std::string law = "linear";
  std::vector<double> frequencies;
  double dwell = 1.0;
  std::string road_class = "C";
  Iso8608Options iso;
  std::string output;
  bool json = false;
};

TimeSeries white(const ExciteOptions& o) {
  require(!(o.sigma && o.psd), "excite white: give --sigma or --psd, not both");
  const double sigma = o.psd ? white_noise_sigma(*o.psd, o.grid.fs) : o.sigma.value_or(1.0);
  return gaussian_noise(sigma, o.grid, o.seed);
}

TimeSeries iso8608(const ExciteOptions& o) {
  Iso8608Options iso = o.iso;
  iso.road_class = parse_road_class(o.road_class);
  return iso8608_profile(iso, o.grid, o.seed);
}

TimeSeries excitation(const ExciteOptions& o) {
  const double amplitude = o.amplitude.value_or(0.01);  // 1 cm, thesis section 2.2
  if (o.kind == "white") return white(o);
  if (o.kind == "uniform") return uniform_noise(amplitude, o.grid, o.seed);
  if (o.kind == "sine") return sine(amplitude, o.frequency, o.grid, o.phase);
  if (o.kind == "sweep") return swept_sine(amplitude, o.f0, o.f1, parse_sweep_law(o.law), o.grid);
  if (o.kind == "stepped") return stepped_sine(amplitude, o.frequencies, o.dwell, o.grid);
  return iso8608(o);
}

void run_excite(const ExciteOptions& o) {
  const TimeSeries u = excitation(o);
  if (!o.output.empty()) write_time_series(o.output, u);
  if (!o.json) return;
  nlohmann::json rms_values = nlohmann::json::object();
  for (Eigen::Index k = 0; k < u.channels(); ++k)
    rms_values[u.names()[static_cast<std::size_t>(k)]] = rms(u.values().col(k));
  nlohmann::json result{{"kind", o.kind},        {"samples", u.samples()},
                        {"fs", o.grid.fs},       {"duration", u.t()(u.samples() - 1)},
                        {"channels", u.names()}, {"rms", rms_values},
                        {"seed", o.seed}};
  if (o.kind == "iso8608") {
    Iso8608Options iso = o.iso;
    iso.road_class = parse_road_class(o.road_class);
    result["gd0_m3"] = iso8608_gd0(iso.road_class);
    result["variance_m2"] = iso8608_variance(iso);
  }
  print_json(result);
}

void add_excite_command(CLI::App& app) {
  auto o = std::make_shared<ExciteOptions>();
  CLI::App* c = app.add_subcommand(
      "excite", "generate a base-excitation signal: white, uniform, sine, sweep, stepped, iso8608");
  c->add_option("KIND", o->kind, "white | uniform | sine | sweep | stepped | iso8608")
      ->required()
      ->check(CLI::IsMember({"white", "uniform", "sine", "sweep", "stepped", "iso8608"}));
  c->add_option("--fs", o->grid.fs, "sample rate, Hz")->capture_default_str();
  c->add_option("--duration", o->grid.duration, "s (samples at k/fs up to it)")
      ->capture_default_str();
  c->add_option("--name", o->grid.name, "column name of the signal")->capture_default_str();
  c->add_option("--seed", o->seed, "mt19937_64 seed (white, uniform, iso8608)")
      ->capture_default_str();
  c->add_option("--amplitude", o->amplitude,
                "uniform: half-range; sine, sweep, stepped: amplitude (default 0.01 m)");
  c->add_option("--sigma", o->sigma, "white: standard deviation (default 1)");
  c->add_option("--psd", o->psd, "white: one-sided PSD level, units²/Hz (instead of --sigma)");
  c->add_option("--frequency", o->frequency, "sine: Hz")->capture_default_str();
  c->add_option("--phase", o->phase, "sine: rad")->capture_default_str();
  c->add_option("--f0", o->f0, "sweep: start frequency, Hz")->capture_default_str();
  c->add_option("--f1", o->f1, "sweep: end frequency, Hz")->capture_default_str();
  c->add_option("--law", o->law, "sweep: linear | log")->capture_default_str();
  c->add_option("--frequencies", o->frequencies, "stepped: f1,f2,... Hz")->delimiter(',');
  c->add_option("--dwell", o->dwell, "stepped: s per frequency")->capture_default_str();
  c->add_option("--class", o->road_class, "iso8608: road class A..H")->capture_default_str();
  c->add_option("--speed", o->iso.speed, "iso8608: vehicle speed, m/s")->capture_default_str();
  c->add_option("--nmin", o->iso.n_min, "iso8608: lowest spatial frequency, cycles/m")
      ->capture_default_str();
  c->add_option("--nmax", o->iso.n_max, "iso8608: highest spatial frequency, cycles/m")
      ->capture_default_str();
  c->add_option("--waviness", o->iso.waviness, "iso8608: w")->capture_default_str();
  c->add_flag("--derivatives", o->iso.derivatives,
              "iso8608: also NAME_vel and NAME_acc (exact derivatives)");
  c->add_option("-o,--output", o->output, "time series (.csv, .npy or .mat): t, then the signal");
  c->add_flag("--json", o->json, "print a summary (samples, rms, ...)");
  c->callback([o] { run_excite(*o); });
}

struct TransmissibilityOptions {
  std::string model;
  std::string base_input;
  std::string output_name;
  bool harmonic = false;
  double fmin = 0.1;
  double fmax = 100.0;
  Eigen::Index points = 1000;
  std::string random;
  std::string window = "hamming";
  Eigen::Index nperseg = 0;
  Eigen::Index noverlap = -1;
  Eigen::Index nfft = 0;
  std::string hold = "foh";
  bool measured = false;
  std::string response;
  TransmissibilityPeakOptions peaks;
  std::string output;
  bool json = false;
};

nlohmann::json json_peaks(const std::vector<TransmissibilityPeak>& peaks) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : peaks)
    list.push_back({{"f_hz", p.f_hz}, {"magnitude", p.magnitude}, {"db", p.db}});
  return list;
}

Vector db(const Vector& magnitude) {
  return magnitude.unaryExpr([](double m) { return 20.0 * std::log10(m); });
}

// The log grid with the exact peak frequencies merged in, so the curve shows the true heights.
Vector harmonic_grid(const TransmissibilityOptions& o,
                     const std::vector<TransmissibilityPeak>& peaks) {
  require(o.points >= 2, "--points: expected at least 2, got {}", o.points);
  const Vector grid = logspace_hz(o.fmin, o.fmax, o.points);
  std::vector<double> f(grid.begin(), grid.end());
  for (const auto& p : peaks) f.push_back(p.f_hz);
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  return Eigen::Map<const Vector>(f.data(), static_cast<Eigen::Index>(f.size()));
}

void run_harmonic(const StateSpace& sys, const TransmissibilityOptions& o) {
  const auto peaks = harmonic_peaks(sys, o.base_input, o.output_name, o.fmin, o.fmax, o.peaks);
  const TransmissibilityCurve t =
      harmonic_transmissibility(sys, o.base_input, o.output_name, harmonic_grid(o, peaks));
  const Vector t_db = db(t.magnitude);
  if (!o.output.empty()) {
    Matrix table(t.f_hz.size(), 3);
    table << t.f_hz, t.magnitude, t_db;
    write_table(o.output, {"f_hz", "magnitude", "db"}, table);
  }
  if (o.json)
    print_json({{"mode", "harmonic"},
                {"peaks", json_peaks(peaks)},
                {"curve",
                 {{"f_hz", json_vector(t.f_hz)},
                  {"magnitude", json_vector(t.magnitude)},
                  {"db", json_vector(t_db)}}}});
}

// A measured record: the base (first column) and the column named as the output; the model is
// only checked to have that base input and displacement output.
TimeSeries measured(const StateSpace& sys, const TransmissibilityOptions& o,
                    const TimeSeries& record) {
  (void)base_displacement_model(sys, o.base_input, o.output_name);
  const Eigen::Index column = record.channel(o.output_name);
  Matrix values(record.samples(), 2);
  values << record.values().col(0), record.values().col(column);
  return TimeSeries(record.t(), std::move(values),
                    std::vector<std::string>{record.names().front(), o.output_name});
}

// The estimate on [fmin, fmax] only (the band of the study; Welch returns 0 … fs/2).
RandomTransmissibility in_band(const RandomTransmissibility& r, double fmin, double fmax) {
  require(fmin >= 0.0 && fmin < fmax, "--fmin and --fmax: expected 0 ≤ fmin < fmax, got {}, {}",
          fmin, fmax);
  std::vector<Eigen::Index> keep;
  for (Eigen::Index k = 0; k < r.f_hz.size(); ++k)
    if (r.f_hz(k) >= fmin && r.f_hz(k) <= fmax) keep.push_back(k);
  require(keep.size() >= 3, "--fmin and --fmax: only {} Welch frequencies in [{}, {}] Hz",
          keep.size(), fmin, fmax);
  return {r.f_hz(keep), r.td(keep), r.h1(keep), r.coherence(keep)};
}

void run_random(const StateSpace& sys, const TransmissibilityOptions& o) {
  const TimeSeries base = read_time_series(o.random);
  require(base.is_uniform(), "{}: expected a uniform time grid", o.random);
  const TimeSeries y =
      o.measured ? measured(sys, o, base)
                 : simulate_base_motion(sys, o.base_input, o.output_name, base,
                                        o.hold == "zoh" ? InputHold::zoh : InputHold::foh);
  if (!o.response.empty()) write_time_series(o.response, y);
  const WelchOptions welch{.fs = 1.0 / base.sample_time(),
                           .window = parse_window_type(o.window),
                           .nperseg = o.nperseg,
                           .noverlap = o.noverlap,
                           .nfft = o.nfft};
  const RandomTransmissibility r =
      in_band(random_transmissibility(y.values().col(0), y.values().col(1), welch), o.fmin, o.fmax);
  const auto peaks = curve_peaks(r.f_hz, r.td, o.peaks);
  const auto peaks_h1 = curve_peaks(r.f_hz, r.h1, o.peaks);
  const Vector td_db = db(r.td), h1_db = db(r.h1);
  if (!o.output.empty()) {
    Matrix table(r.f_hz.size(), 6);
    table << r.f_hz, r.td, td_db, r.h1, h1_db, r.coherence;
    write_table(o.output, {"f_hz", "td", "td_db", "h1", "h1_db", "coherence"}, table);
  }
  if (o.json)
    print_json({{"mode", "random"},
                {"peaks", json_peaks(peaks)},
                {"peaks_h1", json_peaks(peaks_h1)},
                {"curve",
                 {{"f_hz", json_vector(r.f_hz)},
                  {"td", json_vector(r.td)},
                  {"td_db", json_vector(td_db)},
                  {"h1", json_vector(r.h1)},
                  {"h1_db", json_vector(h1_db)},
                  {"coherence", json_vector(r.coherence)}}}});
}

void run_transmissibility(const TransmissibilityOptions& o) {
  const StateSpace sys = read_model(o.model);
  if (o.random.empty())
    run_harmonic(sys, o);
  else
    run_random(sys, o);
}

void add_transmissibility_command(CLI::App& app) {
  auto o = std::make_shared<TransmissibilityOptions>();
  CLI::App* c = app.add_subcommand(
      "transmissibility",
      "displacement transmissibility |x_out/x_b| of a model with a base input (thesis 2.2)");
  add_model_argument(*c, o->model);
  c->add_option("--base-input", o->base_input, "the base(DIR) input of the model")->required();
  c->add_option("--output", o->output_name, "the displacement output (absolute: x_out)")
      ->required();
  CLI::Option* harmonic = c->add_flag("--harmonic", o->harmonic,
                                      "harmonic base motion: ω²|G(jω)| on a log grid (default)");
  c->add_option("--fmin", o->fmin, "band of the curve and the peaks, Hz")->capture_default_str();
  c->add_option("--fmax", o->fmax, "band of the curve and the peaks, Hz")->capture_default_str();
  c->add_option("--points", o->points, "harmonic: grid points (+ the exact peaks)")
      ->capture_default_str();
  c->add_option("--random", o->random,
                "random base motion (.csv, .npy or .mat): t, base displacement [m] (first column), "
                "simulated "
                "with lsim; Welch of base and response (eq. 2-7 and H1)")
      ->excludes(harmonic);
  c->add_flag("--measured", o->measured,
              "random: the file also holds the measured response in a column named as --output "
              "(no simulation)");
  c->add_option("--window", o->window, "random: hamming | hann | rect | blackman")
      ->capture_default_str();
  c->add_option("--nperseg", o->nperseg, "random: Welch segment (0: MATLAB's 8 segments)");
  c->add_option("--noverlap", o->noverlap, "random: overlap (-1: half a segment)");
  c->add_option("--nfft", o->nfft, "random: FFT length (0: MATLAB's)");
  c->add_option("--hold", o->hold, "random: base motion between samples, foh | zoh")
      ->check(CLI::IsMember({"foh", "zoh"}))
      ->capture_default_str();
  c->add_option("--response", o->response, "random: write t, base, output (.csv, .npy or .mat)");
  c->add_option("--min-prominence", o->peaks.min_prominence_db, "peaks: dB over their saddles")
      ->capture_default_str();
  c->add_option("--max-peaks", o->peaks.max_peaks, "peaks: keep the largest k (0: all)")
      ->capture_default_str();
  c->add_option("-o,--output-file", o->output, "the curve as a table (.csv, .npy or .mat)");
  c->add_flag("--json", o->json, "print {\"peaks\": [...], \"curve\": {...}}");
  c->callback([o] { run_transmissibility(*o); });
}

}  // namespace

void add_vibration_commands(CLI::App& app) {
  add_excite_command(app);
  add_transmissibility_command(app);
}

}  // namespace quell::cli
