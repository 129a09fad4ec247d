// quell's own 5-DOF arm (examples/five_dof_arm, issue 20): the interface the checks use —
// `quell modal arm.yaml --modes 10 --json` is the fixed-base, fixed-joint case of thesis Table 2.2,
// each mode with its kind —, the bad extensions' one-line messages, the modal map, and the
// terrain case swept over the workspace against `quell run` at a pose.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_fixture.hpp"
#include "csv_rows.hpp"

namespace quell {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kArmFile = kSource + "/examples/five_dof_arm/arm.yaml";
const std::string kArm = "'" + kArmFile + "'";

// Issue 20's acceptance: every frequency within 1 % of the table.
constexpr double kCalibrated = 0.01;

// Oracle: thesis Table 2.2 (ANSYS, fixed base and joints), frequencies and mode characteristics,
// of `quell modal FILE --modes 10 --json`.
void expect_table_2_2(const CliResult& r) {
  const std::vector<double> table{8.312, 9.797, 22.02, 27.11, 35.96,
                                  47.68, 51.31, 60.11, 62.36, 64.95};
  const std::vector<std::string> kinds{"lateral",    "vertical", "lateral",  "vertical",
                                       "vertical",   "lateral",  "vertical", "ball_screw",
                                       "ball_screw", "lateral"};
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json modes = nlohmann::json::parse(r.out)["modes"];
  ASSERT_EQ(modes.size(), table.size());
  for (std::size_t k = 0; k < table.size(); ++k) {
    EXPECT_NEAR(modes[k]["f_hz"].get<double>() / table[k], 1.0, kCalibrated) << "mode " << k + 1;
    EXPECT_EQ(modes[k]["kind"], kinds[k]) << "mode " << k + 1;
  }
}

TEST_F(CliTest, FiveDofArmIsTable22) {
  expect_table_2_2(quell("modal " + kArm + " --modes 10 --json"));
}

// The parallelogram variant (arm_parallelogram.yaml), calibrated to the same table.
TEST_F(CliTest, FiveDofArmParallelogramIsTable22) {
  expect_table_2_2(quell("modal '" + kSource +
                         "/examples/five_dof_arm/arm_parallelogram.yaml' --modes 10 --json"));
}

// Bad input: an extension outside q4's range, and (with a range that allows it) one at which the
// telescope's overlap vanishes: exit 2, one line naming the joint and the pose.
TEST_F(CliTest, FiveDofArmBadExtensions) {
  const CliResult range = quell("modal " + kArm + " --pose q4=0.6");
  EXPECT_EQ(range.status, 2);
  EXPECT_THAT(range.err, AllOf(HasSubstr("q4 = 0.6 m"), HasSubstr("outside its range")));
  EXPECT_EQ(std::count(range.err.begin(), range.err.end(), '\n'), 1) << range.err;
  std::stringstream text;
  text << std::ifstream(kArmFile).rdbuf();
  std::string yaml = text.str();
  const std::string from = "range: [-0.9, 0.4]";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), "range: [-0.9, 0.6]");
  file("long_stroke.yaml", yaml);
  const CliResult overlap = quell("modal long_stroke.yaml --pose q4=0.55");
  EXPECT_EQ(overlap.status, 2);
  EXPECT_THAT(overlap.err,
              AllOf(HasSubstr("joint 'telescope'"), HasSubstr("vanishes"), HasSubstr("q4=0.55 m")));
  EXPECT_EQ(std::count(overlap.err.begin(), overlap.err.end(), '\n'), 1) << overlap.err;
}

// The modal map of a sweep (`--poses ... --plot`): the SVG, and beside it the CSV whose rows are
// the poses (q4 in metres) and whose columns are the tracked frequencies the JSON gives.
TEST_F(CliTest, FiveDofArmModalMap) {
  const CliResult r =
      quell("modal " + kArm + " --poses q4=-0.3:0.1:0 --modes 4 --plot map.svg --json");
  ASSERT_EQ(r.status, 0) << r.err;
  std::stringstream svg, csv;
  svg << std::ifstream(dir_ / "map.svg").rdbuf();
  csv << std::ifstream(dir_ / "map.csv").rdbuf();
  EXPECT_THAT(svg.str(), HasSubstr("<svg"));
  const nlohmann::json poses = nlohmann::json::parse(r.out)["poses"];
  ASSERT_EQ(poses.size(), 4u);
  std::string line;
  std::getline(csv, line);  // header: the variable, then the modes
  EXPECT_THAT(line, AllOf(HasSubstr("q4 [m]"), HasSubstr("mode 4")));
  for (std::size_t k = 0; k < poses.size(); ++k) {
    ASSERT_TRUE(std::getline(csv, line)) << "row " << k;
    std::stringstream row(line);
    std::string cell;
    std::vector<double> values;
    while (std::getline(row, cell, ',')) values.push_back(std::stod(cell));
    ASSERT_EQ(values.size(), 5u) << line;
    EXPECT_NEAR(values[0], -0.3 + 0.1 * double(k), 1e-12);
    for (std::size_t j = 0; j < 4; ++j)
      EXPECT_NEAR(values[j + 1] / poses[k]["frequencies_hz"][j].get<double>(), 1.0, 1e-9) << line;
  }
}

// The tip under terrain over the workspace (examples/five_dof_arm/case.yaml): `quell sweep` over
// q3 × q4 (2 × 2) records at each point the tip RMS open and closed loop of the study at that
// pose. Oracle: a second path, `quell run` of the case with the pose written into its
// `model.pose` (the same study, built from the file instead of the sweep's pose variables).
TEST_F(CliTest, FiveDofArmTerrainSweepIsTheRunAtItsPose) {
  constexpr double kSameStudy = 1e-9;  // the same computation: rounding only
  const std::string dir = kSource + "/examples/five_dof_arm/";
  const CliResult sweep = quell("sweep '" + dir + "case.yaml' --over q3=0,15deg --over q4=0,0.2 " +
                                "-o arm.db --threads 1");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  ASSERT_EQ(quell("sweep export arm.db --csv arm.csv").status, 0);
  std::stringstream exported, text;
  exported << std::ifstream(dir_ / "arm.csv").rdbuf();
  const auto rows = csv_rows(exported.str());
  ASSERT_EQ(rows.size(), 4u);
  const auto& row = rows[3];  // the last point: q3 = 15°, q4 = 0.2 m
  EXPECT_NEAR(std::stod(row.at("q3")), 15.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(std::stod(row.at("q4")), 0.2);
  EXPECT_EQ(row.at("error"), "");
  text << std::ifstream(dir + "case.yaml").rdbuf();
  std::string yaml = text.str();
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"pose: {q3: 0deg, q4: 0.0}", "pose: {q3: 15deg, q4: 0.2}"},
           {"source: arm.yaml", "source: '" + dir + "arm.yaml'"},
           {"file: terrain.csv", "file: '" + dir + "terrain.csv'"}}) {
    ASSERT_NE(yaml.find(from), std::string::npos) << from;
    yaml.replace(yaml.find(from), from.size(), to);
  }
  file("posed.yaml", yaml);
  const CliResult run = quell("run posed.yaml -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::stringstream results;
  results << std::ifstream(dir_ / "out" / "results.json").rdbuf();
  const nlohmann::json vibration = nlohmann::json::parse(results.str())["vibration"];
  const double open = vibration["rms_open"].get<double>();
  const double closed = vibration["rms_closed"].get<double>();
  EXPECT_NEAR(std::stod(row.at("rms_open")) / open, 1.0, kSameStudy);
  EXPECT_NEAR(std::stod(row.at("rms_closed")) / closed, 1.0, kSameStudy);
}

}  // namespace
}  // namespace quell
