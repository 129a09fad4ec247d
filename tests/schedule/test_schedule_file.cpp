// The schedule file (docs/schedule.md "The schedule file"): the q2 × q3 schedule of
// examples/three_link written and read back. Oracle: the in-memory schedule itself — every
// matrix, and the interpolated controller at a cell's centre, equal to the bit; the file's
// errors name the file and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/schedule/schedule_file.hpp"
#include "quell_test/temp_dir.hpp"
#include "three_link_schedule.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using testing::kThreeLinkDegree;
using testing::matrices_near;
using testing::TempDir;
using testing::thrown_message;

void expect_same_model(const StateSpace& a, const StateSpace& b) {
  EXPECT_TRUE(matrices_near(a.A(), b.A(), 0.0));
  EXPECT_TRUE(matrices_near(a.B(), b.B(), 0.0));
  EXPECT_TRUE(matrices_near(a.C(), b.C(), 0.0));
  EXPECT_TRUE(matrices_near(a.D(), b.D(), 0.0));
  EXPECT_EQ(a.Ts(), b.Ts());
  EXPECT_EQ(a.input_names(), b.input_names());
  EXPECT_EQ(a.output_names(), b.output_names());
  EXPECT_EQ(a.state_names(), b.state_names());
}

TEST(ScheduleFile, ReadsBackTheScheduleAndItsInterpolatedControllerToTheBit) {
  const ScheduledController c = testing::ThreeLink{}.schedule();
  const TempDir dir;
  write_schedule(c, dir / "three_link.json");
  const ScheduledController back = read_schedule(dir / "three_link.json");
  EXPECT_EQ(back.grid.variables, c.grid.variables);
  EXPECT_EQ(back.grid.values, c.grid.values);
  ASSERT_EQ(back.plants.size(), c.plants.size());
  for (std::size_t i = 0; i < c.plants.size(); ++i) {
    expect_same_model(back.plants[i], c.plants[i]);
    EXPECT_TRUE(matrices_near(back.K[i], c.K[i], 0.0)) << i;
    EXPECT_TRUE(matrices_near(back.L[i], c.L[i], 0.0)) << i;
  }
  // the centre of the cell (7.5°, 7.5°): four corners interpolated
  const std::vector<double> centre{7.5 * kThreeLinkDegree, 7.5 * kThreeLinkDegree};
  expect_same_model(scheduled_controller_at(back, centre), scheduled_controller_at(c, centre));
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"three_link.json"})) << "no temporary left";
}

// The file with one member changed by `edit`, then read: the message.
template <class Edit>
std::string error_of_edited(const ScheduledController& c, Edit edit) {
  const TempDir dir;
  write_schedule(c, dir / "s.json");
  nlohmann::json root;
  std::ifstream(dir / "s.json") >> root;
  edit(root);
  std::ofstream(dir / "s.json") << root.dump();
  return thrown_message<FileError>([&] { (void)read_schedule(dir / "s.json"); });
}

TEST(ScheduleFile, NamesTheFileAndTheFieldOfABadEntry) {
  ScheduledController c{.grid = {{"s"}, {{0.0, 1.0}}}, .plants = {}, .K = {}, .L = {}};
  for (const double a : {-1.0, -2.0}) {
    c.plants.emplace_back(Matrix::Constant(1, 1, a), Matrix::Ones(1, 2), Matrix::Ones(1, 1));
    c.K.push_back(Matrix::Ones(2, 1));
    c.L.push_back(Matrix::Ones(1, 1));
  }
  EXPECT_THAT(error_of_edited(c, [](nlohmann::json& j) { j["format"] = "quell-model"; }),
              HasSubstr("s.json: schedule.format is \"quell-model\", expected \"quell-schedule\""));
  EXPECT_THAT(error_of_edited(c, [](nlohmann::json& j) { j["points"][1].erase("L"); }),
              HasSubstr("s.json: schedule.points[1].L is missing"));
  EXPECT_THAT(
      error_of_edited(
          c,
          [](nlohmann::json& j) {
            j["points"][0]["K"] = nlohmann::json::array({nlohmann::json::array({1.0, 2.0})});
          }),
      HasSubstr("s.json: schedule.points[0].K has 1 rows, expected 2x1"));
  EXPECT_THAT(error_of_edited(c,
                              [](nlohmann::json& j) {
                                j["points"][1]["A"] =
                                    nlohmann::json::array({nlohmann::json::array({"x"})});
                              }),
              HasSubstr("s.json: schedule.points[1].A[0][0] is string, expected a number"));
  EXPECT_THAT(
      error_of_edited(
          c, [](nlohmann::json& j) { j["points"][1]["values"] = nlohmann::json::array({0.5}); }),
      HasSubstr("s.json: schedule.points[1].values is not grid point 1 (s = 1)"));
  EXPECT_THAT(
      error_of_edited(c,
                      [](nlohmann::json& j) {
                        j["values"] = nlohmann::json::array({nlohmann::json::array({1.0, 0.0})});
                      }),
      HasSubstr("s.json: schedule s: "));
  EXPECT_THAT(error_of_edited(c, [](nlohmann::json& j) { j["points"].erase(1); }),
              HasSubstr("s.json: schedule.points has 1 points, expected 2 (one per grid point)"));
  const TempDir dir;
  EXPECT_THAT(thrown_message<FileError>([&] { (void)read_schedule(dir / "none.json"); }),
              HasSubstr("none.json: cannot open"));
}

}  // namespace
}  // namespace quell
