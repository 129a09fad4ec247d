// Reader of the stepper-motor file (docs/hardware.md): YAML through yaml-cpp, every error a
// FileError naming the file, line, column and field.
#include "quell/hardware/motor_file.hpp"

#include <fmt/format.h>

#include "quell/base/error.hpp"
#include "quell/yaml/yaml_reader.hpp"

namespace quell::hardware {
namespace {

TorqueTable read_dynamic(const YamlReader& r, const YAML::Node& n) {
  const std::string field = "dynamic_torque";
  r.only_keys(n, field, {"speed_rev_s", "accel_rev_s2", "torque_nm"});
  TorqueTable t;
  t.speed_rev_s = r.axis(r.required(n, "speed_rev_s", field), field + ".speed_rev_s");
  t.accel_rev_s2 = r.axis(r.required(n, "accel_rev_s2", field), field + ".accel_rev_s2");
  const YAML::Node rows = r.required(n, "torque_nm", field);
  const std::string table = field + ".torque_nm";
  const Eigen::Index ns = t.speed_rev_s.size(), na = t.accel_rev_s2.size();
  if (!rows.IsSequence() || Eigen::Index(rows.size()) != ns)
    r.fail(rows, table,
           fmt::format("expected {} rows (one per speed), found {}", ns,
                       rows.IsSequence() ? rows.size() : 0));
  t.torque_nm.resize(ns, na);
  for (Eigen::Index i = 0; i < ns; ++i) {
    const YAML::Node row = rows[std::size_t(i)];
    const std::string where = fmt::format("{}[{}] (speed {} rev/s)", table, i, t.speed_rev_s[i]);
    if (!row.IsSequence() || Eigen::Index(row.size()) != na)
      r.fail(row, where,
             fmt::format("expected {} cells (one per acceleration), found {}", na,
                         row.IsSequence() ? row.size() : 0));
    for (Eigen::Index j = 0; j < na; ++j)
      t.torque_nm(i, j) = r.non_negative(row[std::size_t(j)], fmt::format("{}[{}]", where, j));
  }
  return t;
}

StallTable read_stall(const YamlReader& r, const YAML::Node& n) {
  const std::string field = "stall_torque";
  r.only_keys(n, field, {"speed_rev_s", "max_torque_nm", "current_a"});
  StallTable t;
  t.speed_rev_s = r.axis(r.required(n, "speed_rev_s", field), field + ".speed_rev_s");
  const Eigen::Index ns = t.speed_rev_s.size();
  const auto column = [&](const char* key, bool positive) {
    const YAML::Node node = r.required(n, key, field);
    const std::string name = fmt::format("{}.{}", field, key);
    if (!node.IsSequence() || Eigen::Index(node.size()) != ns)
      r.fail(node, name,
             fmt::format("expected {} values (one per speed), found {}", ns,
                         node.IsSequence() ? node.size() : 0));
    Eigen::VectorXd v(ns);
    for (Eigen::Index i = 0; i < ns; ++i) {
      const std::string entry = fmt::format("{}[{}]", name, i);
      const YAML::Node cell = node[std::size_t(i)];
      v[i] = positive ? r.positive(cell, entry) : r.non_negative(cell, entry);
    }
    return v;
  };
  t.max_torque_nm = column("max_torque_nm", false);
  t.current_a = column("current_a", true);
  return t;
}

}  // namespace

StepperMotor parse_stepper_motor(const std::string& text, const std::string& file) {
  const YamlReader r(file);
  const YAML::Node root = parse_yaml(text, r);
  r.only_keys(
      root, "",
      {"name", "description", "gear_ratio", "holding_torque_nm", "dynamic_torque", "stall_torque"});
  StepperMotor motor;
  motor.name = r.scalar(r.required(root, "name", "motor"), "name");
  motor.gear_ratio = r.positive(r.required(root, "gear_ratio", "motor"), "gear_ratio");
  motor.holding_torque_nm =
      r.non_negative(r.required(root, "holding_torque_nm", "motor"), "holding_torque_nm");
  motor.dynamic = read_dynamic(r, r.required(root, "dynamic_torque", "motor"));
  motor.stall = read_stall(r, r.required(root, "stall_torque", "motor"));
  try {
    validate(motor);
  } catch (const InvalidArgument& e) {
    throw FileError(fmt::format("{}: {}", file, e.what()));
  }
  return motor;
}

StepperMotor read_stepper_motor(const std::string& path) {
  return parse_stepper_motor(read_text_file(path, "motor file"), path);
}

}  // namespace quell::hardware
