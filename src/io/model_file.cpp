// State-space models in matrix files, laid out as MATLAB's `save sys.mat A B C D Ts` and
// jsonencode(struct('A', A, ...)) write them; a flat list (jsonencode of a vector) is given the
// shape the other matrices imply.
#include "quell/io/model_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string_view>

#include "file_content.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;
using Index = Eigen::Index;

constexpr std::string_view needed = "a state-space model needs A, B, C; D and Ts are optional";

// The entry `name` moved out of the set (which keeps an empty one): a model's matrices are not
// copied on their way from the file into the StateSpace (800 states: 5 MB and its page faults
// for each copy).
MatrixEntry take_matrix(MatrixSet& set, const std::string& name, const fs::path& path) {
  require_matrix(set, name, path, needed);
  return std::move(set.find(name)->second);
}

Matrix shaped_A(const fs::path& path, MatrixEntry A) {
  if (!A.flat) return std::move(A.value);
  require<FileError>(A.value.size() <= 1,
                     "{}: A is a flat list of {} numbers, expected a square matrix written as an "
                     "array of rows",
                     io::display(path), A.value.size());
  return A.value.reshaped(A.value.size(), A.value.size());  // [] is 0x0, [a] is 1x1
}

// B of a single-input model (n numbers), of a single-state model (one number per input), or
// of a model without inputs ([]).
Matrix shaped_B(const fs::path& path, MatrixEntry B, Index n) {
  if (!B.flat) return std::move(B.value);
  const Index length = B.value.size();
  if (length == 0) return Matrix(n, 0);
  if (length == n) return B.value;
  if (n == 1) return B.value.transpose();
  throw FileError(fmt::format(
      "{}: B is a flat list of {} numbers, expected {} (one per state, for a single input); "
      "write a B with several inputs as an array of rows",
      io::display(path), length, n));
}

// C of a single-output model (n numbers), of a single-state model (one number per output), or
// of a model without outputs ([]).
Matrix shaped_C(const fs::path& path, MatrixEntry C, Index n) {
  if (!C.flat) return std::move(C.value);
  const Index length = C.value.size();
  if (length == 0) return Matrix(0, n);
  if (length == n) return C.value.transpose();
  if (n == 1) return C.value;
  throw FileError(fmt::format(
      "{}: C is a flat list of {} numbers, expected {} (one per state, for a single output); "
      "write a C with several outputs as an array of rows",
      io::display(path), length, n));
}

// D: zero when absent or a scalar 0 (as MATLAB's ss(A, B, C, 0) allows); a flat list is a row
// (one output) or a column (one input), as B and C say. A model without states tells its inputs
// and outputs only through D, so there D must have its shape.
Matrix shaped_D(const fs::path& path, const MatrixSet& set, const Matrix& B, const Matrix& C,
                Index n) {
  const Index ny = C.rows(), nu = B.cols();
  const auto found = set.find("D");
  if (found == set.end()) return Matrix::Zero(ny, nu);
  const Matrix& D = found->second.value;
  if (n > 0 && D.size() == 1 && D(0, 0) == 0.0) return Matrix::Zero(ny, nu);
  if (!found->second.flat || D.size() == 1) return D;
  if (n > 0 && D.size() == ny * nu && (ny <= 1 || nu <= 1)) return D.reshaped(ny, nu);
  require<FileError>(n > 0,
                     "{}: D is a flat list of {} numbers in a model without states, so its "
                     "shape is unknown; write D as an array of rows",
                     io::display(path), D.size());
  throw FileError(fmt::format(
      "{}: D is a flat list of {} numbers, expected a {}x{} matrix (outputs x inputs, from C "
      "and B){}",
      io::display(path), D.size(), ny, nu, ny == 1 || nu == 1 ? "" : " as an array of rows"));
}

double sample_time(const fs::path& path, const MatrixSet& set) {
  const auto found = set.find("Ts");
  if (found == set.end()) return 0.0;
  const Matrix& Ts = found->second.value;
  require<FileError>(Ts.size() == 1, "{}: Ts must be a scalar, got a {}x{} matrix",
                     io::display(path), Ts.rows(), Ts.cols());
  return Ts(0, 0);
}

const std::vector<std::string>* names(const fs::path& path, const io::FileContent& content,
                                      const std::string& key) {
  const auto numbers = content.matrices.find(key);
  require<FileError>(numbers == content.matrices.end() || numbers->second.value.size() == 0,
                     "{}: {} must be a list of strings, got numbers", io::display(path), key);
  const auto found = content.strings.find(key);
  return found == content.strings.end() ? nullptr : &found->second;
}

// InputGroup: a struct of 1-based input numbers per group (MATLAB's InputGroup), 0-based here.
StateSpace::Groups input_groups(const fs::path& path, const io::FileContent& content, Index nu) {
  const auto found = content.structs.find("InputGroup");
  require<FileError>(found != content.structs.end() || !content.matrices.contains("InputGroup"),
                     "{}: InputGroup must be a struct of input numbers per group, got a matrix",
                     io::display(path));
  StateSpace::Groups groups;
  if (found == content.structs.end()) return groups;
  for (const auto& [name, entry] : found->second) {
    auto& positions = groups[name];
    for (Index k = 0; k < entry.value.size(); ++k) {
      const double number = entry.value.reshaped()[k];
      require<FileError>(number >= 1 && number <= double(nu) && number == std::floor(number),
                         "{}: InputGroup.{}: entry {} is {}, expected an input number 1..{}",
                         io::display(path), name, k + 1, number, nu);
      positions.push_back(Index(number) - 1);
    }
  }
  return groups;
}

StateSpace named(StateSpace sys, const fs::path& path, const io::FileContent& content) {
  if (const auto* list = names(path, content, "InputName"))
    sys = std::move(sys).with_input_names(*list);
  if (const auto* list = names(path, content, "OutputName"))
    sys = std::move(sys).with_output_names(*list);
  if (const auto* list = names(path, content, "StateName"))
    sys = std::move(sys).with_state_names(*list);
  StateSpace::Groups groups = input_groups(path, content, sys.nu());
  return std::move(sys).with_input_groups(std::move(groups));  // checks repeats
}

// The input groups as MATLAB stores them: a struct of 1-based input numbers (1×k doubles).
io::StructSet group_struct(const StateSpace& sys) {
  if (sys.input_groups().empty()) return {};
  MatrixSet fields;
  for (const auto& [name, positions] : sys.input_groups()) {
    Matrix numbers(1, Index(positions.size()));
    for (std::size_t k = 0; k < positions.size(); ++k)
      numbers(0, Index(k)) = double(positions[k] + 1);
    fields[name] = {std::move(numbers), false};
  }
  return {{"InputGroup", std::move(fields)}};
}

}  // namespace

StateSpace read_model(const fs::path& path) {
  io::FileContent content = io::read_file_content(path);
  MatrixSet& set = content.matrices;
  Matrix A = shaped_A(path, take_matrix(set, "A", path));
  Matrix B = shaped_B(path, take_matrix(set, "B", path), A.rows());
  Matrix C = shaped_C(path, take_matrix(set, "C", path), A.rows());
  Matrix D = shaped_D(path, set, B, C, A.rows());
  const double Ts = sample_time(path, set);
  try {
    return named(StateSpace(std::move(A), std::move(B), std::move(C), std::move(D), Ts), path,
                 content);
  } catch (const InvalidArgument& error) {
    throw FileError(fmt::format("{}: {}", io::display(path), error.what()));
  }
}

void write_model(const StateSpace& sys, const fs::path& path) {
  const std::map<std::string, Matrix> matrices{{"A", sys.A()},
                                               {"B", sys.B()},
                                               {"C", sys.C()},
                                               {"D", sys.D()},
                                               {"Ts", Matrix::Constant(1, 1, sys.Ts())}};
  io::StringLists strings;
  if (sys.nu() > 0) strings["InputName"] = sys.input_names();
  if (sys.ny() > 0) strings["OutputName"] = sys.output_names();
  if (sys.nx() > 0) strings["StateName"] = sys.state_names();
  io::write_file_content(path, matrices, strings, group_struct(sys));
}

}  // namespace quell
