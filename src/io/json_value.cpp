// Numbers and matrices as JSON values. JSON (RFC 8259) has no non-finite numbers, so they are
// written as the strings "inf", "-inf", "nan"; nlohmann::json prints finite doubles with the
// shortest representation that reads back to the same double (round trip exact).
#include "quell/io/json_value.hpp"

#include <cmath>

namespace quell {

nlohmann::json json_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

nlohmann::json json_number(const std::optional<double>& value) {
  return value ? json_number(*value) : nlohmann::json();
}

nlohmann::json json_matrix(const Matrix& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(json_number(M(i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json json_vector(const Vector& v) {
  nlohmann::json values = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) values.push_back(json_number(v(i)));
  return values;
}

nlohmann::json json_complex(const ComplexVector& v) {
  nlohmann::json values = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    values.push_back(nlohmann::json::array({json_number(v(i).real()), json_number(v(i).imag())}));
  return values;
}

}  // namespace quell
