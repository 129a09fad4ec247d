// quell dss FILE: a descriptor model E x' = A x + B u, y = C x + D u (MATLAB dss) from a matrix
// file: its finite poles and the number of infinite ones, its zeros (SLICOT AG08BD), its Gramians
// and their Cholesky factors (SG03AD, SG03BD) when it is stable with E invertible, and -o its
// explicit state-space form (E⁻¹A, E⁻¹B, C, D) when E is invertible.
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "quell/analysis/descriptor_analysis.hpp"
#include "quell/analysis/zero.hpp"
#include "quell/base/error.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/model_file.hpp"

namespace quell::cli {
namespace {

struct DssOptions {
  std::string file, output;
  double Ts = 0.0;
  bool json = false;
};

DescriptorSystem read_descriptor(const DssOptions& options) {
  const MatrixSet set = read_matrices(options.file);
  const auto get = [&](const char* name) -> const Matrix& {
    return require_matrix(set, name, options.file).value;
  };
  const Matrix& A = get("A");
  const Matrix& B = get("B");
  const Matrix& C = get("C");
  const Matrix D = set.contains("D") ? set.at("D").value : Matrix::Zero(C.rows(), B.cols());
  const Matrix E = set.contains("E") ? set.at("E").value : Matrix::Identity(A.rows(), A.cols());
  try {
    return DescriptorSystem(E, A, B, C, D, options.Ts);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(fmt::format("{}: {}", options.file, e.what()));
  }
}

void run_dss(const DssOptions& options) {
  const DescriptorSystem sys = read_descriptor(options);
  const GeneralizedEigenvalues p = poles(sys);
  std::optional<StateSpace> explicit_model;
  if (p.infinite == 0) explicit_model = explicit_state_space(sys);
  if (!options.output.empty()) {
    require(explicit_model.has_value(),
            "{}: E is singular ({} infinite poles): the model has no explicit state-space form to "
            "write",
            options.file, p.infinite);
    write_model(*explicit_model, options.output);
  }
  const bool stable =
      p.infinite == 0 && std::all_of(p.finite.begin(), p.finite.end(), [&](Complex l) {
        return sys.is_discrete() ? std::abs(l) < 1.0 : l.real() < 0.0;
      });
  if (options.json) {
    const DescriptorZeros z = zero(sys);
    nlohmann::json result = {{"poles", json_complex(p.finite)},
                             {"infinite_poles", p.infinite},
                             {"zeros", json_complex(z.finite)},
                             {"infinite_zeros", z.infinite},
                             {"explicit", explicit_model.has_value()}};
    if (stable) {
      result["Wc"] = json_matrix(gram(sys, GramianType::controllability));
      result["Wo"] = json_matrix(gram(sys, GramianType::observability));
      result["Rc"] = json_matrix(gram_factor(sys, GramianType::controllability));
      result["Ro"] = json_matrix(gram_factor(sys, GramianType::observability));
    }
    return print_json(result);
  }
  for (const Complex& l : p.finite) fmt::print("{:+.17g} {:+.17g}i\n", l.real(), l.imag());
  fmt::print(stderr, "dss: {} finite poles, {} infinite\n", p.finite.size(), p.infinite);
}

}  // namespace

void add_dss_command(CLI::App& app) {
  auto options = std::make_shared<DssOptions>();
  CLI::App* command = app.add_subcommand(
      "dss",
      "descriptor model E x' = A x + B u (MATLAB dss): poles, zeros, Gramians, explicit form");
  command
      ->add_option("FILE", options->file, "matrix file with E (default I), A, B, C, D (default 0)")
      ->required();
  command->add_option("--ts", options->Ts, "sample time (0: continuous)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", options->output,
                      "write the explicit model (E^-1 A, E^-1 B, C, D) (.mat or .json)");
  command->add_flag("--json", options->json,
                    "print {\"poles\", \"infinite_poles\", \"zeros\", \"infinite_zeros\", "
                    "\"explicit\", \"Wc\"?, \"Wo\"?, \"Rc\"?, \"Ro\"?}");
  command->callback([options] { run_dss(*options); });
}

}  // namespace quell::cli
