// The frequency response table of quell fitfrf (NAME_re, NAME_im per output over f in Hz) as the
// complex samples that vector fitting takes (Gustavsen & Semlyen 1999, §2: f(s_k) per frequency).
#include "quell/identification/frequency_response_table.hpp"

#include <fmt/ranges.h>

#include <algorithm>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"

namespace quell {
namespace {

// Every NAME whose NAME_re and NAME_im are both columns, in the order of the NAME_re columns.
std::vector<std::string> complex_columns(const std::vector<std::string>& names) {
  std::vector<std::string> outputs;
  for (const std::string& name : names)
    if (name.size() > 3 && name.ends_with("_re")) {
      std::string output = name.substr(0, name.size() - 3);
      if (std::find(names.begin(), names.end(), output + "_im") != names.end())
        outputs.push_back(std::move(output));
    }
  return outputs;
}

Eigen::Index column(const TimeSeries& table, const std::string& name, std::string_view source) {
  const auto& names = table.names();
  const auto it = std::find(names.begin(), names.end(), name);
  require(it != names.end(), "{}: no column '{}' (the columns are: f, {})", source,
          valid_utf8(name), valid_utf8(fmt::format("{}", fmt::join(names, ", "))));
  return it - names.begin();
}

}  // namespace

FrequencyResponseTable frequency_response_table(const TimeSeries& table,
                                                std::vector<std::string> outputs, double fmin,
                                                double fmax, std::string_view source) {
  if (outputs.empty()) outputs = complex_columns(table.names());
  require(!outputs.empty(), "{}: no NAME_re, NAME_im columns (the columns are: f, {})", source,
          valid_utf8(fmt::format("{}", fmt::join(table.names(), ", "))));
  require(fmin < fmax, "{}: the lowest frequency {} Hz must be below the highest {} Hz", source,
          fmin, fmax);
  std::vector<Eigen::Index> re, im;
  for (const std::string& name : outputs) {
    re.push_back(column(table, name + "_re", source));
    im.push_back(column(table, name + "_im", source));
  }
  std::vector<double> f;
  std::vector<ComplexMatrix> response;
  for (Eigen::Index k = 0; k < table.samples(); ++k) {
    if (!(table.t()(k) >= fmin && table.t()(k) <= fmax)) continue;
    f.push_back(table.t()(k));
    ComplexMatrix& h = response.emplace_back(Eigen::Index(outputs.size()), 1);
    for (std::size_t i = 0; i < outputs.size(); ++i)
      h(Eigen::Index(i)) = Complex(table.values()(k, re[i]), table.values()(k, im[i]));
  }
  return {std::move(outputs), Eigen::Map<const Vector>(f.data(), Eigen::Index(f.size())),
          std::move(response)};
}

}  // namespace quell
