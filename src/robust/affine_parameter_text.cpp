// The text of an uncertain mass, stiffness or actuator gain (`--param`): comma-separated fields
// made into the lumped mass, the spring or the actuator gain of uncertain_second_order.cpp (Zhou,
// Doyle & Glover 1996, §10.2).
#include "quell/robust/affine_parameter_text.hpp"

#include <charconv>
#include <string>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"

namespace quell {
namespace {

std::vector<std::string_view> split_commas(std::string_view text) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    fields.push_back(text.substr(start, comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

template <class T>
T param_number(std::string_view field, std::string_view text, std::string_view what) {
  T value{};
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  require(!field.empty() && error == std::errc{} && end == field.data() + field.size(),
          "--param '{}': {} is '{}' (expected a number)", text, what, field);
  return value;
}

}  // namespace

AffineParameter parse_affine_parameter(std::string_view text, Eigen::Index n) {
  require(is_valid_utf8(text), "--param '{}': not UTF-8 text", valid_utf8(text));
  const std::vector<std::string_view> f = split_commas(text);
  require(f.size() >= 6 && (f[0] == "spring" || f[0] == "mass" || f[0] == "gain"),
          "--param '{}': expected 'spring,NAME,NOMINAL,LOWER,UPPER,A,B', "
          "'mass,NAME,NOMINAL,LOWER,UPPER,DOF[,DOF...]' or 'gain,NAME,NOMINAL,LOWER,UPPER,INPUT'",
          text);
  const UncertainParameter parameter =
      uncertain_range(std::string(f[1]), param_number<double>(f[2], text, "the nominal"),
                      param_number<double>(f[3], text, "the lower end"),
                      param_number<double>(f[4], text, "the upper end"));
  if (f[0] == "gain") {
    require(f.size() == 6,
            "--param '{}': an actuator gain needs one INPUT, got {} fields after "
            "the range",
            text, f.size() - 5);
    return actuator_gain(parameter, param_number<Eigen::Index>(f[5], text, "the input"));
  }
  if (f[0] == "spring") {
    require(f.size() == 7, "--param '{}': a spring needs two DOFs A,B (B = -1: ground), got {}",
            text, f.size() - 5);
    return spring(parameter, param_number<Eigen::Index>(f[5], text, "DOF A"),
                  param_number<Eigen::Index>(f[6], text, "DOF B"), n);
  }
  std::vector<Eigen::Index> dofs;
  for (std::size_t k = 5; k < f.size(); ++k)
    dofs.push_back(param_number<Eigen::Index>(f[k], text, "a DOF"));
  return lumped_mass(parameter, dofs, n);
}

}  // namespace quell
