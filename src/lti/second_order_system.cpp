#include "quell/lti/second_order_system.hpp"

#include "quell/base/error.hpp"

namespace quell {
namespace {

template <class M>
void check_shape(const M& m, const char* name, Eigen::Index rows, Eigen::Index cols) {
  require(m.rows() == rows && m.cols() == cols, "second-order system: {} must be {}x{}, got {}x{}",
          name, rows, cols, m.rows(), m.cols());
}

void check_finite(const Eigen::SparseMatrix<double>& m, const char* name) {
  for (Eigen::Index k = 0; k < m.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(m, k); it; ++it)
      require(std::isfinite(it.value()),
              "second-order system: {}({},{}) is {}, expected a finite number", name, it.row() + 1,
              it.col() + 1, it.value());
}

void check_finite(const Eigen::MatrixXd& m, const char* name) {
  require(m.allFinite(), "second-order system: {} holds a non-finite entry", name);
}

void check_name_count(const std::vector<std::string>& names, const char* what, Eigen::Index count) {
  require(std::ssize(names) == count, "second-order system: expected {} {} names, got {}", count,
          what, names.size());
}

}  // namespace

void check(const SecondOrderSystem& s) {
  const Eigen::Index n = s.M.rows(), m = s.F.cols(), p = s.Cd.rows();
  check_shape(s.M, "M", n, n);
  check_shape(s.C, "C", n, n);
  check_shape(s.K, "K", n, n);
  check_shape(s.F, "F", n, m);
  check_shape(s.Cd, "Cd", p, n);
  check_shape(s.Cv, "Cv", p, n);
  check_shape(s.Ca, "Ca", p, n);
  check_shape(s.base_displacement, "base_displacement", p, m);
  check_shape(s.base_velocity, "base_velocity", p, m);
  check_shape(s.base_acceleration, "base_acceleration", p, m);
  check_finite(s.M, "M");
  check_finite(s.C, "C");
  check_finite(s.K, "K");
  check_finite(s.F, "F");
  check_finite(s.Cd, "Cd");
  check_finite(s.Cv, "Cv");
  check_finite(s.Ca, "Ca");
  check_finite(s.base_displacement, "base_displacement");
  check_finite(s.base_velocity, "base_velocity");
  check_finite(s.base_acceleration, "base_acceleration");
  check_name_count(s.input_names, "input", m);
  check_name_count(s.output_names, "output", p);
}

}  // namespace quell
