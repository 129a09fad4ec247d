#include "quell/lti/state_space.hpp"

#include <algorithm>
#include <set>
#include <utility>

#include "quell/base/error.hpp"

namespace quell {
namespace {

void require_shape(const Matrix& M, const char* name, Eigen::Index rows, Eigen::Index cols) {
  require(M.rows() == rows && M.cols() == cols, "state-space model: {} must be {}x{}, got {}x{}",
          name, rows, cols, M.rows(), M.cols());
}

void require_finite(const Matrix& M, const char* name) {
  if (M.allFinite()) return;  // vectorized; the entry is searched for only to name it
  for (Eigen::Index j = 0; j < M.cols(); ++j)
    for (Eigen::Index i = 0; i < M.rows(); ++i)
      require(std::isfinite(M(i, j)),
              "state-space model: {}({},{}) is {}, expected a finite number", name, i + 1, j + 1,
              M(i, j));
}

void require_names(const std::vector<std::string>& names, const char* what, Eigen::Index count) {
  require(std::ssize(names) == count, "state-space model: expected {} {} names, got {}", count,
          what, names.size());
  std::set<std::string> seen;
  for (const auto& name : names) {
    require(!name.empty(), "state-space model: {} names must not be empty", what);
    require(seen.insert(name).second, "state-space model: {} name '{}' is repeated", what, name);
  }
}

}  // namespace

std::vector<std::string> numbered_names(std::string_view prefix, Eigen::Index count) {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(count));
  for (Eigen::Index i = 1; i <= count; ++i) names.push_back(fmt::format("{}{}", prefix, i));
  return names;
}

StateSpace::StateSpace(Matrix A, Matrix B, Matrix C, Matrix D, double Ts)
    : A_(std::move(A)), B_(std::move(B)), C_(std::move(C)), D_(std::move(D)), Ts_(Ts) {
  require(A_.rows() == A_.cols(), "state-space model: A must be square, got {}x{}", A_.rows(),
          A_.cols());
  const Eigen::Index n = A_.rows();
  // An empty B or C carries no count of inputs/outputs of its own: take it from D.
  if (B_.size() == 0 && n == 0) B_.resize(0, D_.cols());
  if (C_.size() == 0 && n == 0) C_.resize(D_.rows(), 0);
  require_shape(B_, "B", n, B_.cols());
  require_shape(C_, "C", C_.rows(), n);
  require_shape(D_, "D", C_.rows(), B_.cols());
  require_finite(A_, "A");
  require_finite(B_, "B");
  require_finite(C_, "C");
  require_finite(D_, "D");
  require(std::isfinite(Ts_) && Ts_ >= 0.0,
          "state-space model: sample time Ts must be 0 (continuous) or positive, got {}", Ts_);
  input_names_ = numbered_names("u", nu());
  output_names_ = numbered_names("y", ny());
  state_names_ = numbered_names("x", nx());
}

StateSpace::StateSpace(Matrix A, Matrix B, Matrix C)
    : StateSpace(A, B, C, Matrix::Zero(C.rows(), B.cols())) {}

StateSpace StateSpace::gain(Matrix D, double Ts) {
  const Eigen::Index p = D.rows(), m = D.cols();
  return StateSpace(Matrix(0, 0), Matrix(0, m), Matrix(p, 0), std::move(D), Ts);
}

StateSpace StateSpace::with_input_names(std::vector<std::string> names) const& {
  return StateSpace(*this).with_input_names(std::move(names));
}

StateSpace StateSpace::with_input_names(std::vector<std::string> names) && {
  require_names(names, "input", nu());
  input_names_ = std::move(names);
  return std::move(*this);
}

StateSpace StateSpace::with_output_names(std::vector<std::string> names) const& {
  return StateSpace(*this).with_output_names(std::move(names));
}

StateSpace StateSpace::with_output_names(std::vector<std::string> names) && {
  require_names(names, "output", ny());
  output_names_ = std::move(names);
  return std::move(*this);
}

StateSpace StateSpace::with_state_names(std::vector<std::string> names) const& {
  return StateSpace(*this).with_state_names(std::move(names));
}

StateSpace StateSpace::with_state_names(std::vector<std::string> names) && {
  require_names(names, "state", nx());
  state_names_ = std::move(names);
  return std::move(*this);
}

StateSpace StateSpace::with_input_groups(Groups groups) const& {
  return StateSpace(*this).with_input_groups(std::move(groups));
}

StateSpace StateSpace::with_input_groups(Groups groups) && {
  for (const auto& [name, positions] : groups) {
    require(!name.empty(), "state-space model: input group names must not be empty");
    std::set<Index> seen;
    for (const Index k : positions) {
      require(k >= 0 && k < nu(),
              "state-space model: input group '{}' names input {}, expected 1..{}", name, k + 1,
              nu());
      require(seen.insert(k).second, "state-space model: input group '{}' repeats input {}", name,
              k + 1);
    }
  }
  input_groups_ = std::move(groups);
  return std::move(*this);
}

const std::vector<StateSpace::Index>& StateSpace::input_group(std::string_view name) const {
  const auto it = input_groups_.find(std::string(name));
  if (it == input_groups_.end()) {
    std::vector<std::string> names;
    for (const auto& group : input_groups_) names.push_back(group.first);
    throw InvalidArgument(
        fmt::format("state-space model: no input group '{}' (the groups are: {})", name,
                    names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
  }
  return it->second;
}

StateSpace StateSpace::with_signals_of(const StateSpace& other) const& {
  return StateSpace(*this).with_signals_of(other);
}

StateSpace StateSpace::with_signals_of(const StateSpace& other) && {
  require(other.nu() == nu() && other.ny() == ny(),
          "state-space model: cannot take the signals of a model with {} inputs and {} outputs for "
          "one with {} and {}",
          other.nu(), other.ny(), nu(), ny());
  input_names_ = other.input_names_;
  output_names_ = other.output_names_;
  input_groups_ = other.input_groups_;
  return std::move(*this);
}

namespace {
Eigen::Index find_name(const std::vector<std::string>& names, std::string_view name,
                       const char* what) {
  const auto it = std::find(names.begin(), names.end(), name);
  require(it != names.end(), "state-space model: no {} named '{}' (the {}s are: {})", what, name,
          what, fmt::join(names, ", "));
  return it - names.begin();
}
}  // namespace

StateSpace::Index StateSpace::input_index(std::string_view name) const {
  return find_name(input_names_, name, "input");
}

StateSpace::Index StateSpace::output_index(std::string_view name) const {
  return find_name(output_names_, name, "output");
}

}  // namespace quell
