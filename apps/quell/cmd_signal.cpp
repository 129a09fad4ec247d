// quell welch / tfestimate / fft / fir / filter / filtfilt: spectra of time series (.csv, .npy or
// .mat; the `t` column gives the samples' order; the rate is --fs), FIR design, and filtering of
// their columns.
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/time_series_file.hpp"
#include "quell/signal/fft.hpp"
#include "quell/signal/filter.hpp"
#include "quell/signal/fir1.hpp"
#include "quell/signal/spectrum_peaks.hpp"
#include "quell/signal/welch.hpp"

namespace quell::cli {
namespace {

// The Welch options as given on the command line (the library checks them).
struct SpectrumOptions {
  double fs = 0.0;
  std::string window = "hamming";
  std::string symmetry = "symmetric";
  Eigen::Index nperseg = 0;
  Eigen::Index noverlap = -1;
  Eigen::Index nfft = 0;
  bool twosided = false;
  std::string detrend = "none";
  bool json = false;
  std::string output;

  WelchOptions welch() const {
    return {
        .fs = fs,
        .window = parse_window_type(window),
        .symmetry = symmetry == "periodic" ? WindowSymmetry::periodic : WindowSymmetry::symmetric,
        .nperseg = nperseg,
        .noverlap = noverlap,
        .nfft = nfft,
        .onesided = !twosided,
        .detrend_mean = detrend == "constant",
        .detrend_linear = detrend == "linear"};
  }
};

struct WelchCommand {
  std::string signal;
  SpectrumOptions spectrum;
};

struct TfestimateCommand {
  std::string input;
  std::string output_signal;
  SpectrumOptions spectrum;
};

struct FftCommand {
  std::string signal;
  double fs = 0.0;
  Eigen::Index peaks = 0;
  bool json = false;
  std::string output;
};

struct FirCommand {
  Eigen::Index order = 0;
  std::vector<double> cutoff;
  std::string type = "low";
  std::string window = "hamming";
  std::string method = "matlab";
  bool noscale = false;
  bool json = false;
  std::string output;
};

struct FilterCommand {
  std::vector<double> b;
  std::vector<double> a{1.0};
  std::string input;
  std::string output;
  bool json = false;
};

Vector to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size()));
}

nlohmann::json json_columns(const Matrix& m) {
  nlohmann::json columns = nlohmann::json::array();
  for (Eigen::Index j = 0; j < m.cols(); ++j) columns.push_back(json_vector(m.col(j)));
  return columns;
}

// A table whose first column is the frequency f, then the given columns.
void write_frequency_table(const std::string& path, const Vector& f,
                           const std::vector<std::string>& names, const Matrix& values) {
  std::vector<std::string> header{"f"};
  header.insert(header.end(), names.begin(), names.end());
  Matrix table(f.size(), values.cols() + 1);
  table << f, values;
  write_table(path, header, table);
}

void run_welch(const WelchCommand& c) {
  const TimeSeries x = read_time_series(c.signal);
  const Spectrum s = welch(x.values(), c.spectrum.welch());
  if (!c.spectrum.output.empty()) write_frequency_table(c.spectrum.output, s.f, x.names(), s.psd);
  if (c.spectrum.json)
    print_json({{"f", json_vector(s.f)}, {"psd", json_columns(s.psd)}, {"names", x.names()}});
}

void run_tfestimate(const TfestimateCommand& c) {
  const TimeSeries u = read_time_series(c.input);
  const TimeSeries y = read_time_series(c.output_signal);
  require(u.channels() == 1, "{}: expected one input signal column besides t, got {}", c.input,
          u.channels());
  require(u.samples() == y.samples(), "{} has {} samples, {} has {}: expected equally many",
          c.input, u.samples(), c.output_signal, y.samples());
  const WelchOptions options = c.spectrum.welch();
  Vector f;
  Matrix re(0, 0), im(0, 0), coherence(0, 0);
  std::vector<std::string> names;
  for (Eigen::Index j = 0; j < y.channels(); ++j) {
    const TransferEstimate t = tfestimate(u.values().col(0), y.values().col(j), options);
    if (j == 0) {
      f = t.f;
      re.resize(f.size(), y.channels());
      im.resize(f.size(), y.channels());
      coherence.resize(f.size(), y.channels());
    }
    re.col(j) = t.h.real();
    im.col(j) = t.h.imag();
    coherence.col(j) = t.coherence;
    const std::string& name = y.names()[static_cast<std::size_t>(j)];
    names.insert(names.end(), {name + "_re", name + "_im", name + "_coherence"});
  }
  if (!c.spectrum.output.empty()) {
    Matrix columns(f.size(), 3 * y.channels());
    for (Eigen::Index j = 0; j < y.channels(); ++j)
      columns.middleCols(3 * j, 3) << re.col(j), im.col(j), coherence.col(j);
    write_frequency_table(c.spectrum.output, f, names, columns);
  }
  if (c.spectrum.json)
    print_json({{"f", json_vector(f)},
                {"re", json_columns(re)},
                {"im", json_columns(im)},
                {"coherence", json_columns(coherence)},
                {"names", y.names()}});
}

nlohmann::json json_peaks(const AmplitudeSpectrum& s, Eigen::Index count) {
  nlohmann::json all = nlohmann::json::array();
  for (Eigen::Index j = 0; j < s.amplitude.cols(); ++j) {
    nlohmann::json column = nlohmann::json::array();
    for (const SpectrumPeak& p : find_spectrum_peaks(s.f, s.amplitude.col(j), {.max_peaks = count}))
      column.push_back(
          {{"frequency", json_number(p.frequency)}, {"amplitude", json_number(p.value)}});
    all.push_back(column);
  }
  return all;
}

void run_fft(const FftCommand& c) {
  require(c.peaks >= 0, "--peaks: expected ≥ 0, got {}", c.peaks);
  const TimeSeries x = read_time_series(c.signal);
  const AmplitudeSpectrum s = amplitude_spectrum(x.values(), c.fs);
  if (!c.output.empty()) write_frequency_table(c.output, s.f, x.names(), s.amplitude);
  if (!c.json) return;
  nlohmann::json result{
      {"f", json_vector(s.f)}, {"amplitude", json_columns(s.amplitude)}, {"names", x.names()}};
  if (c.peaks > 0) result["peaks"] = json_peaks(s, c.peaks);
  print_json(result);
}

void run_fir(const FirCommand& c) {
  const Vector b = fir1(
      c.order, to_vector(c.cutoff), parse_fir_type(c.type),
      {.window = parse_window_type(c.window),
       .scale = !c.noscale,
       .method = c.method == "octave" ? FirMethod::octave_frequency_sampling : FirMethod::window});
  if (b.size() != c.order + 1)
    fmt::print(stderr,
               "quell fir: order {} incremented to {}: a passband at Nyquist needs an "
               "even order (as MATLAB fir1)\n",
               c.order, b.size() - 1);
  if (!c.output.empty()) write_table(c.output, {"b"}, b);
  if (c.json || c.output.empty()) print_json({{"b", json_vector(b)}});
}

void run_filter(const FilterCommand& c, bool zero_phase) {
  const TimeSeries x = read_time_series(c.input);
  const Vector b = to_vector(c.b), a = to_vector(c.a);
  const Matrix y = zero_phase ? filtfilt(b, a, x.values()) : filter(b, a, x.values());
  const TimeSeries result(x.t(), y, x.names());
  if (!c.output.empty()) write_time_series(c.output, result);
  if (c.json) {
    nlohmann::json out{{"t", json_vector(result.t())}};
    for (Eigen::Index j = 0; j < y.cols(); ++j)
      out[x.names()[static_cast<std::size_t>(j)]] = json_vector(y.col(j));
    print_json(out);
  }
}

void add_spectrum_options(CLI::App& command, SpectrumOptions& o) {
  command.add_option("--fs", o.fs, "sample rate, Hz")->required();
  command.add_option("--window", o.window, "hamming, hann, rect or blackman")
      ->capture_default_str();
  command
      .add_option("--symmetry", o.symmetry,
                  "symmetric (MATLAB pwelch) or periodic (scipy.signal.welch) window")
      ->check(CLI::IsMember({"symmetric", "periodic"}))
      ->capture_default_str();
  command.add_option("--nperseg", o.nperseg, "segment length (default: 8 segments, as MATLAB)");
  command.add_option("--noverlap", o.noverlap, "overlap in samples (default: half a segment)");
  command.add_option("--nfft", o.nfft, "FFT length ≥ nperseg (default: max(256, 2^⌈log2 L⌉))");
  command.add_flag("--twosided", o.twosided, "two-sided spectrum on [0, fs)");
  command
      .add_option("--detrend", o.detrend,
                  "per segment: none (MATLAB), constant (the mean; SciPy's default) or linear")
      ->check(CLI::IsMember({"none", "constant", "linear"}))
      ->capture_default_str();
  command.add_flag("--json", o.json, "print the result as one JSON object");
  command.add_option("-o,--output", o.output,
                     "write the result (.csv, .npy or .mat; first column f)");
}

void add_welch_command(CLI::App& app) {
  auto c = std::make_shared<WelchCommand>();
  CLI::App* welch = app.add_subcommand("welch", "power spectral density (Welch, as pwelch)");
  welch
      ->add_option("SIGNAL", c->signal,
                   "time series (.csv, .npy or .mat): t, then one column per signal")
      ->required();
  add_spectrum_options(*welch, c->spectrum);
  welch->callback([c] { run_welch(*c); });
}

void add_tfestimate_command(CLI::App& app) {
  auto c = std::make_shared<TfestimateCommand>();
  CLI::App* tf = app.add_subcommand("tfestimate", "H1 transfer estimate and coherence (Welch)");
  tf->add_option("IN", c->input, "time series (.csv, .npy or .mat): t, the input signal")
      ->required();
  tf->add_option("OUT", c->output_signal,
                 "time series (.csv, .npy or .mat): t, one column per output signal")
      ->required();
  add_spectrum_options(*tf, c->spectrum);
  tf->callback([c] { run_tfestimate(*c); });
}

void add_fft_command(CLI::App& app) {
  auto c = std::make_shared<FftCommand>();
  CLI::App* fft = app.add_subcommand("fft", "one-sided amplitude spectrum (and its peaks)");
  fft->add_option("SIGNAL", c->signal,
                  "time series (.csv, .npy or .mat): t, then one column per signal")
      ->required();
  fft->add_option("--fs", c->fs, "sample rate, Hz")->required();
  fft->add_option("--peaks", c->peaks, "report the k largest peaks of each column");
  fft->add_flag("--json", c->json, "print {\"f\", \"amplitude\", [\"peaks\"]}");
  fft->add_option("-o,--output", c->output,
                  "write the spectrum (.csv, .npy or .mat; first column f)");
  fft->callback([c] { run_fft(*c); });
}

void add_fir_command(CLI::App& app) {
  auto c = std::make_shared<FirCommand>();
  CLI::App* fir = app.add_subcommand("fir", "window-method FIR design (MATLAB fir1)");
  fir->add_option("--order", c->order, "filter order n (n + 1 coefficients)")->required();
  fir->add_option("--cutoff", c->cutoff, "band edges in (0, 1), 1 = Nyquist: w1[,w2...]")
      ->required()
      ->delimiter(',');
  fir->add_option("--type", c->type, "low, high, bandpass, stop, dc-0 or dc-1")
      ->capture_default_str();
  fir->add_option("--window", c->window, "hamming, hann, rect or blackman")->capture_default_str();
  fir->add_option("--method", c->method, "matlab (windowed ideal response) or octave (fir2)")
      ->check(CLI::IsMember({"matlab", "octave"}))
      ->capture_default_str();
  fir->add_flag("--noscale", c->noscale, "do not scale the passband gain to 1");
  fir->add_flag("--json", c->json, "print {\"b\": [...]} (also the default without -o)");
  fir->add_option("-o,--output", c->output,
                  "write the coefficients (.csv, .npy or .mat; column b)");
  fir->callback([c] { run_fir(*c); });
}

void add_filter_command(CLI::App& app, const char* name, const char* description, bool zero_phase) {
  auto c = std::make_shared<FilterCommand>();
  CLI::App* command = app.add_subcommand(name, description);
  command
      ->add_option("IN", c->input,
                   "time series (.csv, .npy or .mat): t, then one column per signal")
      ->required();
  command->add_option("--b", c->b, "numerator b0,b1,...")->required()->delimiter(',');
  command->add_option("--a", c->a, "denominator a0,a1,... (default 1: FIR)")->delimiter(',');
  command->add_option("-o,--output", c->output, "write the filtered signals (.csv, .npy or .mat)");
  command->add_flag("--json", c->json, "print {\"t\": [...], NAME: [...], ...}");
  command->callback([c, zero_phase] { run_filter(*c, zero_phase); });
}

}  // namespace

void add_signal_commands(CLI::App& app) {
  add_welch_command(app);
  add_tfestimate_command(app);
  add_fft_command(app);
  add_fir_command(app);
  add_filter_command(app, "filter",
                     "filter time series columns with b/a (direct form II transposed)", false);
  add_filter_command(app, "filtfilt", "zero-phase forward-backward filtering (MATLAB filtfilt)",
                     true);
}

}  // namespace quell::cli
