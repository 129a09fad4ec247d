// Test helper: reads the stored reference files of tests/signal/data (written by the scripts
// there) as JSON.
#pragma once

#include <Eigen/Core>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace quell::testing {

inline nlohmann::json read_signal_reference(const std::string& name) {
  std::ifstream in(std::string(QUELL_SIGNAL_DATA) + "/" + name);
  if (!in) throw std::runtime_error("cannot open the reference file " + name);
  return nlohmann::json::parse(in);
}

inline Eigen::VectorXd json_to_vector(const nlohmann::json& array) {
  const std::vector<double> values = array.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace quell::testing
