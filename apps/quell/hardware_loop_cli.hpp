// What `quell loop --actuators/--sensor/--delay` and `quell design-feasible` share: the checks
// of the hardware options against the plant, and the results of a sampled-data loop run as JSON
// and as files: DIR/response.csv (t, the performance outputs, requested_C and applied_C per
// control), DIR/saturation.csv (one row per saturation interval) and DIR/report.json (the
// JSON), each written atomically.
#pragma once

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "quell/base/error.hpp"
#include "quell/hardware/hardware_loop.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/json_value.hpp"
#include "quell/lti/delay.hpp"

namespace quell::cli {

// --delay T (s) in samples of Ts by --delay-rounding (exact: an error naming the nearest
// multiples when T/Ts is not whole; up: the next whole sample).
inline Eigen::Index loop_delay_samples(double T, double Ts, const std::string& rounding) {
  require(rounding == "exact" || rounding == "up",
          "--delay-rounding must be 'exact' or 'up', found '{}'", rounding);
  try {
    return delay_samples(T, Ts, rounding == "up" ? DelayRounding::up : DelayRounding::exact);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(fmt::format("--delay {}: {}", T, e.what()));
  }
}

// Every actuator of `file` drives one of the loop's controls and reads outputs of the plant:
// FileError "FILE: actuators[i].FIELD: ..." otherwise.
inline void check_actuator_names(const std::string& file,
                                 const std::vector<hardware::ActuatorSpec>& list,
                                 const StateSpace& plant,
                                 const std::vector<std::string>& controls) {
  const auto among = [](const std::string& name, const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  for (std::size_t i = 0; i < list.size(); ++i) {
    const hardware::ActuatorSpec& a = list[i];
    if (!among(a.control, controls))
      throw FileError(
          fmt::format("{}: actuators[{}].control: '{}' is not one of the loop's "
                      "control inputs ({})",
                      file, i, a.control, fmt::join(controls, ", ")));
    for (const std::string& output : {a.rate_output, a.accel_output})
      if (!output.empty() && !among(output, plant.output_names()))
        throw FileError(fmt::format("{}: actuators[{}]: '{}' is not a plant output ({})", file, i,
                                    output, fmt::join(plant.output_names(), ", ")));
  }
}

inline nlohmann::json actuator_json(const hardware::ActuatorReport& a) {
  nlohmann::json intervals = nlohmann::json::array();
  for (const hardware::SaturationInterval& s : a.saturation)
    intervals.push_back({{"start", json_number(s.start)},
                         {"end", json_number(s.end)},
                         {"duration", json_number(s.duration)},
                         {"worst_ratio", json_number(s.worst_ratio)}});
  return {{"control", a.control},
          {"feasible", a.feasible},
          {"peak_request", json_number(a.peak_request)},
          {"peak_applied", json_number(a.peak_applied)},
          {"worst_ratio", json_number(a.worst_ratio)},
          {"saturated_fraction", json_number(a.saturated_fraction)},
          {"peak_rate", json_number(a.peak_rate)},
          {"max_rate", json_number(a.max_rate)},
          {"peak_accel", json_number(a.peak_accel)},
          {"max_accel", json_number(a.max_accel)},
          {"saturation", intervals}};
}

// {"diverged", "diverged_at", "samples", "rms": {output: m}, "peak": {...}, "actuators": [...]}.
inline nlohmann::json hardware_loop_json(const hardware::HardwareLoopResult& r) {
  nlohmann::json rms = nlohmann::json::object(), peak = nlohmann::json::object();
  for (std::size_t i = 0; i < r.performance_names.size(); ++i) {
    rms[r.performance_names[i]] = json_number(r.rms(Eigen::Index(i)));
    peak[r.performance_names[i]] = json_number(r.peak(Eigen::Index(i)));
  }
  nlohmann::json actuators = nlohmann::json::array();
  for (const hardware::ActuatorReport& a : r.actuators) actuators.push_back(actuator_json(a));
  return {{"diverged", r.diverged}, {"diverged_at", json_number(r.diverged_at)},
          {"samples", r.t.size()},  {"rms", rms},
          {"peak", peak},           {"actuators", actuators}};
}

inline void write_saturation_csv(const std::filesystem::path& path,
                                 const hardware::HardwareLoopResult& r) {
  write_atomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary);
    out << "control,start,end,duration,worst_ratio\n";
    for (const hardware::ActuatorReport& a : r.actuators)
      for (const hardware::SaturationInterval& s : a.saturation)
        out << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g}\n", a.control, s.start, s.end,
                           s.duration, s.worst_ratio);
  });
}

// response.csv, saturation.csv and report.json (`report`) in `directory`, created if missing.
inline void write_hardware_loop(const std::filesystem::path& directory,
                                const hardware::HardwareLoopResult& r,
                                const nlohmann::json& report) {
  std::filesystem::create_directories(directory);
  std::vector<std::string> names = r.performance_names;
  for (const std::string& c : r.control_names) names.push_back("requested_" + c);
  for (const std::string& c : r.control_names) names.push_back("applied_" + c);
  Matrix values(r.t.size(), Eigen::Index(names.size()));
  values << r.performance, r.requested, r.applied;
  write_csv(directory / "response.csv", TimeSeries(r.t, values, names));
  write_saturation_csv(directory / "saturation.csv", r);
  write_text_atomically(directory / "report.json", report.dump(2) + "\n");
}

}  // namespace quell::cli
