#include "quell/lti/second_order_system.hpp"

#include "quell/base/error.hpp"

namespace quell {
namespace {

template <class M>
void require_shape(const M& m, const char* name, Eigen::Index rows, Eigen::Index cols) {
  require(m.rows() == rows && m.cols() == cols, "second-order system: {} must be {}x{}, got {}x{}",
          name, rows, cols, m.rows(), m.cols());
}

void require_finite(const Eigen::SparseMatrix<double>& m, const char* name) {
  for (Eigen::Index k = 0; k < m.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(m, k); it; ++it)
      require(std::isfinite(it.value()),
              "second-order system: {}({},{}) is {}, expected a finite number", name, it.row() + 1,
              it.col() + 1, it.value());
}

void require_finite(const Eigen::MatrixXd& m, const char* name) {
  require(m.allFinite(), "second-order system: {} holds a non-finite entry", name);
}

void require_names(const std::vector<std::string>& names, const char* what, Eigen::Index count) {
  require(std::ssize(names) == count, "second-order system: expected {} {} names, got {}", count,
          what, names.size());
}

}  // namespace

void check(const SecondOrderSystem& s) {
  const Eigen::Index n = s.M.rows(), m = s.F.cols(), p = s.Cd.rows();
  require_shape(s.M, "M", n, n);
  require_shape(s.C, "C", n, n);
  require_shape(s.K, "K", n, n);
  require_shape(s.F, "F", n, m);
  require_shape(s.Cd, "Cd", p, n);
  require_shape(s.Cv, "Cv", p, n);
  require_shape(s.Ca, "Ca", p, n);
  require_shape(s.base_displacement, "base_displacement", p, m);
  require_shape(s.base_velocity, "base_velocity", p, m);
  require_shape(s.base_acceleration, "base_acceleration", p, m);
  require_finite(s.M, "M");
  require_finite(s.C, "C");
  require_finite(s.K, "K");
  require_finite(s.F, "F");
  require_finite(s.Cd, "Cd");
  require_finite(s.Cv, "Cv");
  require_finite(s.Ca, "Ca");
  require_finite(s.base_displacement, "base_displacement");
  require_finite(s.base_velocity, "base_velocity");
  require_finite(s.base_acceleration, "base_acceleration");
  require_names(s.input_names, "input", m);
  require_names(s.output_names, "output", p);
}

}  // namespace quell
