// The disturbance and the vibration evaluation of `quell run` (docs/case-file.md): the case's
// disturbance as a time series (quell/vibration's seeded generators, ISO 8608 terrain or a CSV
// column), and the loop's frequency response (the displacement transmissibility for a base
// input) open vs closed with its peaks as thesis Table 2.3, the random estimate from the
// disturbance run (H1, Welch) and the PSD of the output.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "case_file.hpp"
#include "report.hpp"
#include "run_control.hpp"

namespace quell::cli {

// The disturbance on the grid t_k = k·dt, k = 0 … round(duration/dt): the generator sampled
// every `hold` seconds (default dt) and each value held to the next (zero-order hold), one
// channel named after the plant input. Throws as the generators (InvalidArgument) and read_csv.
TimeSeries disturbance_series(const DisturbanceCase& d);

// The frequency grid of the evaluation and the figures: `points` log-spaced from fmin to fmax.
Vector evaluation_frequencies(const VibrationCase& v, const ModalModel& modes);

struct DisturbanceInfo {
  // The disturbance is an enforced base acceleration: the curves are ω²|G|, the displacement
  // transmissibility; otherwise |G| of the disturbance-to-output loop.
  bool base_input = false;
  bool relative_output = false;  // the output is relative to the base: |x_rel / x_b|
  // A broadband disturbance (random, swept, a record): the top of its band, where the random
  // estimate ends (the generator's Nyquist frequency 1/(2·hold), or a sweep's f1). None for
  // sines: no random estimate.
  std::optional<double> band_hz;
};

// What the case's disturbance is (none: the excitation, sines), at `input`, seen at `output`.
DisturbanceInfo disturbance_info(const std::optional<DisturbanceCase>& d, const PlantSpecs& specs,
                                 const std::string& input, const std::string& output);

nlohmann::json vibration_stage(const ControlLoops& loops, const TimeSeries& d,
                               const DisturbanceInfo& info, const VibrationCase& v,
                               const Vector& f_hz, const std::filesystem::path& dir,
                               Figures& figures);

}  // namespace quell::cli
