// libFuzzer harness: the records of quell ident and quell modes (docs/cli.md), several
// experiments in one input: the text up to each line `---` is one CSV record (read_time_series;
// at most kExperiments). Each goes the CLI's way: the sample checks (find_clipping,
// find_outliers), uneven times made uniform (resample_uniform at 100 Hz, as --resample 100),
// then N4SID (SLICOT IB01AD/IB01BD) of all of them, the first column the input and
// the others the outputs, at order 2.
#include <fmt/format.h>

#include <vector>

#include "fuzz_input.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/io/time_series_file.hpp"
#include "quell/signal/sample_checks.hpp"

namespace {

constexpr std::size_t kExperiments = 3;
constexpr Eigen::Index kMostSamples = 2000;  // keeps an input fast; the readers have no limit
constexpr Eigen::Index kMostChannels = 8;    // resample_uniform's limit is per channel

std::vector<std::string_view> records_of(std::string_view text) {
  std::vector<std::string_view> records;
  while (records.size() + 1 < kExperiments) {
    const std::size_t end = text.find("\n---\n");
    if (end == std::string_view::npos) break;
    records.push_back(text.substr(0, end + 1));
    text.remove_prefix(end + 5);
  }
  records.push_back(text);
  return records;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quell::fuzz::run([&] {
    std::vector<quell::Matrix> u, y;
    double Ts = 0.0;
    for (const std::string_view record : records_of(quell::fuzz::text_of(data, size))) {
      const std::string extension = fmt::format("_{}.csv", u.size());
      quell::TimeSeries series = quell::read_time_series(quell::fuzz::input_file(
          reinterpret_cast<const std::uint8_t*>(record.data()), record.size(), extension));
      if (series.samples() > kMostSamples || series.channels() > kMostChannels) return;
      quell::find_clipping(series.values());
      quell::find_outliers(series.values(), quell::HampelOptions{});
      if (!series.is_uniform()) {
        series = quell::resample_uniform(series, 100.0);
        if (series.samples() > kMostSamples) return;
      }
      Ts = series.sample_time();
      if (series.channels() < 2) return;
      u.push_back(series.values().leftCols(1));
      y.push_back(series.values().rightCols(series.channels() - 1));
    }
    quell::n4sid(u, y, Ts, {.order = 2});
  });
}
