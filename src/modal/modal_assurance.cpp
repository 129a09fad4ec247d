// Modal assurance criterion (Allemang & Brown 1982) and the pairing of two sets of modes by the
// assignment of largest total MAC: the Hungarian method (Kuhn 1955, Munkres 1957) in its O(k³)
// shortest-augmenting-path form with row and column potentials (Jonker & Volgenant, "A shortest
// augmenting path algorithm for dense and sparse linear assignment problems", Computing 38, 1987).
#include "quell/modal/modal_assurance.hpp"

#include <algorithm>
#include <limits>

#include "quell/base/error.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// The columns of a in 1/‖·‖ scale, after the checks of the contract.
template <typename Shapes>
Shapes normalized_columns(const Shapes& a, const char* name) {
  require(a.allFinite(), "modal_assurance: the shapes {} must be finite", name);
  Shapes unit = a;
  for (Index j = 0; j < a.cols(); ++j) {
    const double length = a.col(j).norm();
    require(length > 0.0, "modal_assurance: shape {} of {} is zero", j + 1, name);
    unit.col(j) /= length;
  }
  return unit;
}

// The assignment of least total cost of the square matrix `cost`: column of each row.
std::vector<Index> least_cost_assignment(const Matrix& cost) {
  const Index k = cost.rows();
  constexpr double inf = std::numeric_limits<double>::infinity();
  // 1-based arrays with a virtual row/column 0, as in the shortest-augmenting-path method.
  std::vector<double> u(std::size_t(k + 1), 0.0), v(std::size_t(k + 1), 0.0);
  std::vector<Index> row_of(std::size_t(k + 1), 0), way(std::size_t(k + 1), 0);
  for (Index i = 1; i <= k; ++i) {
    row_of[0] = i;
    Index column = 0;
    std::vector<double> slack(std::size_t(k + 1), inf);
    std::vector<bool> used(std::size_t(k + 1), false);
    do {
      used[std::size_t(column)] = true;
      const Index row = row_of[std::size_t(column)];
      double delta = inf;
      Index next = 0;
      for (Index j = 1; j <= k; ++j) {
        if (used[std::size_t(j)]) continue;
        const double reduced = cost(row - 1, j - 1) - u[std::size_t(row)] - v[std::size_t(j)];
        if (reduced < slack[std::size_t(j)]) {
          slack[std::size_t(j)] = reduced;
          way[std::size_t(j)] = column;
        }
        if (slack[std::size_t(j)] < delta) {
          delta = slack[std::size_t(j)];
          next = j;
        }
      }
      for (Index j = 0; j <= k; ++j) {
        if (used[std::size_t(j)]) {
          u[std::size_t(row_of[std::size_t(j)])] += delta;
          v[std::size_t(j)] -= delta;
        } else {
          slack[std::size_t(j)] -= delta;
        }
      }
      column = next;
    } while (row_of[std::size_t(column)] != 0);
    do {  // augment along the path back to the virtual column
      const Index previous = way[std::size_t(column)];
      row_of[std::size_t(column)] = row_of[std::size_t(previous)];
      column = previous;
    } while (column != 0);
  }
  std::vector<Index> column_of(std::size_t(k), 0);
  for (Index j = 1; j <= k; ++j) column_of[std::size_t(row_of[std::size_t(j)] - 1)] = j - 1;
  return column_of;
}

// |aᴴb|² of the unit columns (real shapes in real arithmetic); rounding can pass 1.
template <typename Shapes>
Matrix assurance(const Shapes& a, const Shapes& b) {
  require(a.rows() == b.rows(),
          "modal_assurance: the shapes must have the same rows (DOFs), got {} and {}", a.rows(),
          b.rows());
  const Shapes cross = normalized_columns(a, "a").adjoint() * normalized_columns(b, "b");
  return cross.cwiseAbs2().cwiseMin(1.0);
}

}  // namespace

Matrix modal_assurance(const ComplexMatrix& a, const ComplexMatrix& b) { return assurance(a, b); }

Matrix modal_assurance(const Matrix& a, const Matrix& b) { return assurance(a, b); }

std::vector<int> pair_modes(const Matrix& mac, double threshold) {
  require(threshold >= 0.0 && threshold <= 1.0, "pair_modes: threshold must be in [0, 1], got {}",
          threshold);
  require(mac.allFinite() && (mac.size() == 0 || (mac.minCoeff() >= 0.0 && mac.maxCoeff() <= 1.0)),
          "pair_modes: the MAC entries must be in [0, 1]");
  const Index k = std::max(mac.rows(), mac.cols());
  Matrix cost = Matrix::Ones(k, k);  // a padded row or column pairs at MAC 0
  cost.topLeftCorner(mac.rows(), mac.cols()) -= mac;
  const std::vector<Index> column_of = least_cost_assignment(cost);
  std::vector<int> paired(std::size_t(mac.rows()), -1);
  for (Index i = 0; i < mac.rows(); ++i) {
    const Index j = column_of[std::size_t(i)];
    if (j < mac.cols() && mac(i, j) >= threshold && mac(i, j) > 0.0)
      paired[std::size_t(i)] = static_cast<int>(j);
  }
  return paired;
}

}  // namespace quell
