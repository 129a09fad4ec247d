// Reading an uncertain second-order plant for the robust commands: the matrices of a file and
// the parameters of `--param` options, made into the exact LFT of quell::uncertain_second_order
// (Zhou, Doyle & Glover 1996, §10.2).
#include "uncertain_plant_input.hpp"

#include <fmt/format.h>

#include <charconv>
#include <string_view>

#include "quell/base/error.hpp"
#include "quell/io/matrix_file.hpp"

namespace quell::cli {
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
T param_number(std::string_view field, const std::string& text, std::string_view what) {
  T value{};
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  require(!field.empty() && error == std::errc{} && end == field.data() + field.size(),
          "--param '{}': {} is '{}' (expected a number)", text, what, field);
  return value;
}

}  // namespace

SecondOrderSystem read_second_order_system(const std::string& path) {
  const MatrixSet set = read_matrices(path);
  const auto get = [&](const char* name) { return require_matrix(set, name, path).value; };
  SecondOrderSystem s;
  const Matrix M = get("M"), K = get("K");
  s.M = M.sparseView();
  s.K = K.sparseView();
  s.F = get("F");
  s.Cd = get("Cd");
  const auto optional = [&](const char* name, Eigen::Index rows, Eigen::Index cols) {
    const auto it = set.find(name);
    return it == set.end() ? Matrix(Matrix::Zero(rows, cols)) : it->second.value;
  };
  const Eigen::Index n = M.rows(), m = s.F.cols(), p = s.Cd.rows();
  s.C = optional("C", n, n).sparseView();
  s.Cv = optional("Cv", p, n);
  s.Ca = optional("Ca", p, n);
  s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(p, m);
  for (Eigen::Index j = 0; j < m; ++j) s.input_names.push_back(fmt::format("u{}", j + 1));
  for (Eigen::Index i = 0; i < p; ++i) s.output_names.push_back(fmt::format("y{}", i + 1));
  try {
    check(s);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(fmt::format("{}: {}", path, e.what()));
  }
  return s;
}

AffineParameter parse_affine_parameter(const std::string& text, Eigen::Index n) {
  const std::vector<std::string_view> f = split_commas(text);
  require(f.size() >= 6 && (f[0] == "spring" || f[0] == "mass"),
          "--param '{}': expected 'spring,NAME,NOMINAL,LOWER,UPPER,A,B' or "
          "'mass,NAME,NOMINAL,LOWER,UPPER,DOF[,DOF...]'",
          text);
  const UncertainParameter parameter =
      uncertain_range(std::string(f[1]), param_number<double>(f[2], text, "the nominal"),
                      param_number<double>(f[3], text, "the lower end"),
                      param_number<double>(f[4], text, "the upper end"));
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

UncertainModel read_uncertain_plant(const std::string& path,
                                    const std::vector<std::string>& params) {
  const SecondOrderSystem system = read_second_order_system(path);
  require(!params.empty(),
          "{}: no uncertain parameters (expected at least one --param spring,... or mass,...)",
          path);
  std::vector<AffineParameter> parameters;
  for (const std::string& text : params)
    parameters.push_back(parse_affine_parameter(text, system.n()));
  return uncertain_second_order(system, parameters);
}

}  // namespace quell::cli
