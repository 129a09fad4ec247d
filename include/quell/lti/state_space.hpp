// StateSpace: a linear time-invariant model x' = A x + B u, y = C x + D u (continuous, Ts = 0)
// or x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k] (discrete, sample time Ts > 0).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "quell/linalg/types.hpp"

namespace quell {

// A value type that cannot hold an invalid model: the constructor checks that A is n×n, B n×m,
// C p×n, D p×m, every entry finite, Ts ≥ 0 and finite, and that names (when given) are as many
// as the signals they name. Default names are u1..um, y1..yp, x1..xn.
class StateSpace {
 public:
  using Index = Eigen::Index;

  // Throws InvalidArgument naming the offending matrix, its expected and actual size.
  StateSpace(Matrix A, Matrix B, Matrix C, Matrix D, double Ts = 0.0);
  // D = 0 of the size implied by B and C.
  StateSpace(Matrix A, Matrix B, Matrix C);
  // A static gain y = D u (no states).
  static StateSpace gain(Matrix D, double Ts = 0.0);

  const Matrix& A() const { return A_; }
  const Matrix& B() const { return B_; }
  const Matrix& C() const { return C_; }
  const Matrix& D() const { return D_; }
  double Ts() const { return Ts_; }
  bool is_discrete() const { return Ts_ > 0.0; }

  Index nx() const { return A_.rows(); }
  Index nu() const { return B_.cols(); }
  Index ny() const { return C_.rows(); }

  const std::vector<std::string>& input_names() const { return input_names_; }
  const std::vector<std::string>& output_names() const { return output_names_; }
  const std::vector<std::string>& state_names() const { return state_names_; }

  // Return a copy with new names; throws InvalidArgument if the count is wrong or a name is
  // empty or repeated. The with_* of a temporary (&&) move its matrices instead of copying
  // them, so that chains on a model just built cost nothing.
  StateSpace with_input_names(std::vector<std::string> names) const&;
  StateSpace with_input_names(std::vector<std::string> names) &&;
  StateSpace with_output_names(std::vector<std::string> names) const&;
  StateSpace with_output_names(std::vector<std::string> names) &&;
  StateSpace with_state_names(std::vector<std::string> names) const&;
  StateSpace with_state_names(std::vector<std::string> names) &&;

  // MATLAB's InputGroup: named sets of input positions (0-based), e.g. "control" and
  // "disturbance" of a plant. Models built by quell's interconnections carry none.
  using Groups = std::map<std::string, std::vector<Index>>;
  const Groups& input_groups() const { return input_groups_; }
  // Throws InvalidArgument for an empty group name, a position outside 0..nu−1 or one repeated
  // within a group.
  StateSpace with_input_groups(Groups groups) const&;
  StateSpace with_input_groups(Groups groups) &&;
  // The positions of group `name`; throws InvalidArgument listing the groups.
  const std::vector<Index>& input_group(std::string_view name) const;

  // This model's matrices with the input and output names and the input groups of `other`
  // (which must have as many inputs and outputs): for transformations that keep the signals
  // and change the states (balreal, reduction, discretization).
  StateSpace with_signals_of(const StateSpace& other) const&;
  StateSpace with_signals_of(const StateSpace& other) &&;

  // Position of a named input/output; throws InvalidArgument listing the valid names.
  Index input_index(std::string_view name) const;
  Index output_index(std::string_view name) const;

 private:
  Matrix A_, B_, C_, D_;
  double Ts_ = 0.0;
  std::vector<std::string> input_names_, output_names_, state_names_;
  Groups input_groups_;
};

// Default signal names: prefix1..prefixN.
std::vector<std::string> numbered_names(std::string_view prefix, Eigen::Index count);

}  // namespace quell
