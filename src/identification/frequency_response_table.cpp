// A measured frequency response table read into vector fitting's input (the columns of MATLAB's
// tfestimate H1 as `quell tfestimate -o` writes them: f, NAME_re, NAME_im, NAME_coherence).
#include "quell/identification/frequency_response_table.hpp"

#include <fmt/ranges.h>

#include <numbers>

#include "quell/base/error.hpp"
#include "quell/identification/measured_experiments.hpp"

namespace quell {

MeasuredFrequencyResponse frequency_response_table(const TimeSeries& table,
                                                   std::vector<std::string> outputs, double fmin,
                                                   double fmax, const std::string& field,
                                                   const std::string& source) {
  if (outputs.empty())
    for (const std::string& name : table.names())
      if (name.size() > 3 && name.ends_with("_re"))
        outputs.push_back(name.substr(0, name.size() - 3));
  require(!outputs.empty(), "{}: no NAME_re, NAME_im columns (the columns are: f, {})", source,
          fmt::join(table.names(), ", "));
  require(fmin < fmax, "{}: the band's lower end {} Hz must be below its upper end {} Hz", source,
          fmin, fmax);
  MeasuredFrequencyResponse r{.outputs = outputs};
  std::vector<double> w;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const Matrix parts =
        named_columns(table, {outputs[i] + "_re", outputs[i] + "_im"}, field, source);
    for (Eigen::Index k = 0, row = 0; k < table.samples(); ++k) {
      if (table.t()(k) < fmin || table.t()(k) > fmax) continue;
      if (i == 0) {
        w.push_back(2 * std::numbers::pi * table.t()(k));
        r.response.emplace_back(Eigen::Index(outputs.size()), 1);
      }
      r.response[std::size_t(row++)](Eigen::Index(i)) = Complex(parts(k, 0), parts(k, 1));
    }
  }
  r.w = Eigen::Map<const Vector>(w.data(), Eigen::Index(w.size()));
  return r;
}

}  // namespace quell
