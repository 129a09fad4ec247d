// Reading YAML input files (yaml-cpp) with messages that name the place: every error is a
// quell::FileError "FILE:LINE:COLUMN: FIELD: message", and unknown keys get the nearest valid one.
//
//   const YamlReader r("motor.yaml");
//   r.only_keys(root, "motor", {"name", "gear_ratio", "torque_table"});
//   const double N = r.positive(r.required(root, "gear_ratio", "motor"), "motor.gear_ratio");
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "quell/base/source_location.hpp"
#include "quell/base/text.hpp"  // read_text_file: the files a YamlReader parses

namespace quell {

// 1-based line and column of a node (0 when yaml-cpp does not know it).
SourceLocation source_location(const YAML::Node& n);

// The reading context: the file name, for messages.
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(SourceLocation where, std::string_view field,
                         std::string_view message) const;
  [[noreturn]] void fail(const YAML::Node& n, std::string_view field,
                         std::string_view message) const;

  std::string scalar(const YAML::Node& n, std::string_view field) const;
  double number(const YAML::Node& n, std::string_view field) const;    // finite
  double positive(const YAML::Node& n, std::string_view field) const;  // > 0
  double non_negative(const YAML::Node& n, std::string_view field) const;
  int count(const YAML::Node& n, std::string_view field) const;  // whole number >= 1
  int integer(const YAML::Node& n, std::string_view field, int low,
              int high) const;                                      // whole number in low..high
  bool boolean(const YAML::Node& n, std::string_view field) const;  // true / false
  // A list of exactly `size` numbers (size ≤ 3).
  Eigen::Vector3d vector(const YAML::Node& n, std::string_view field, std::size_t size) const;
  // A list of finite numbers (any length ≥ 1).
  std::vector<double> numbers(const YAML::Node& n, std::string_view field) const;
  // The axis of a table: ≥ 2 numbers, each > 0 and greater than the one before (each failure
  // names the entry, FIELD[i]).
  Eigen::VectorXd axis(const YAML::Node& n, std::string_view field) const;

  // Checks that n is a map and every key is one of `keys` (else the nearest valid name); the
  // failure names FIELD.KEY (KEY alone for an empty FIELD: the top level).
  void only_keys(const YAML::Node& n, std::string_view field,
                 const std::vector<std::string>& keys) const;
  // n[key], or a failure naming the missing key (or n, a scalar where a map was expected).
  YAML::Node required(const YAML::Node& n, const char* key, std::string_view field) const;

 private:
  std::string file_;
};

// Parses YAML text (a failure at yaml-cpp's line and column when it is not valid YAML; at the
// first byte that is not UTF-8, "byte 0xNN is not UTF-8 text", before yaml-cpp reads it).
YAML::Node parse_yaml(std::string_view text, const YamlReader& reader);

}  // namespace quell
