// `quell schedule … -o SCHEDULE.json` and `quell codegen SCHEDULE.json --schedule` end to end
// (docs/schedule.md "The schedule file", docs/codegen.md "A scheduled controller"): the q2 × q3
// schedule of examples/three_link written, generated at 1 kHz, and the generated C compiled on the
// host and run along a pose path against the library's scheduled controller of the file in
// double (ScheduledSampledController). Oracles: the sizes by hand (6 points, 14 states, 4 corners
// of a dense step), the float32 bound the command reports, one line and exit 2 for a bad file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_fixture.hpp"
#include "quell/codegen/compiled_controller.hpp"
#include "quell/codegen/host_in_the_loop.hpp"
#include "quell/schedule/discrete_schedule.hpp"
#include "quell/schedule/schedule_file.hpp"

namespace quell {
namespace {

const std::string kThreeLink =
    "schedule '" + kSource +
    "/examples/three_link/structure.yaml' --inputs tau1=joint1:rz "
    "'tau2=torque(link2@0:rz,joint2:rz)' 'tau3=torque(link3@0:rz,joint3:rz)' --outputs tip:uy "
    "joint1:rz link2@0:rz link3@0:rz --zeta 0.005 --q-output 1e4 --rn 1e-6 --modes 7 "
    "--design-modes 7 --poses q2=0:15:30deg --poses q3=0:15:15deg --between 1";

TEST_F(CliTest, ScheduleFileGeneratesCodeThatFollowsTheScheduleInDouble) {
  const CliResult designed = quell(kThreeLink + " -o s.json");
  ASSERT_EQ(designed.status, 0) << designed.err;
  const CliResult run =
      quell("codegen s.json --schedule --ts 1e-3 --target c99 --prefix sched -o gen --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["grid_points"], 6);
  EXPECT_EQ(r["states"], 14);
  EXPECT_EQ(r["measurements"], 4);
  EXPECT_EQ(r["commands"], 3);
  EXPECT_EQ(r["multiply_adds_per_step"], 4 * ((3 + 14) * (14 + 4) + 3 + 14));
  EXPECT_EQ(r["coefficients"], 6 * (14 * 14 + 14 * (4 + 3) + 4 * 3));
  // q2 0 → 30° → 0 and q3 0 → 15° → 0 over 1000 samples, measurements uniform in [−1, 1)
  constexpr Eigen::Index kSamples = 1000;
  Matrix y(kSamples, 6);
  std::mt19937_64 random(5489);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (Eigen::Index k = 0; k < kSamples; ++k) {
    for (Eigen::Index j = 0; j < 4; ++j) y(k, j) = uniform(random);
    const double s = double(k) / double(kSamples - 1);
    y(k, 4) = std::numbers::pi / 6 * (1.0 - std::abs(2.0 * s - 1.0));
    y(k, 5) = std::numbers::pi / 12 * (1.0 - std::abs(2.0 * s - 1.0));
  }
  ScheduledSampledController reference(discretize_schedule(read_schedule(dir_ / "s.json"), 1e-3));
  codegen::CompiledController compiled(dir_ / "gen", "sched", 1e-3, 6, 3);
  const codegen::ControllerDeviation dev = codegen::controller_deviation(reference, compiled, y);
  EXPECT_GT(dev.max_command_deviation, 0.0);
  EXPECT_LE(dev.max_command_deviation, r["float32_error_bound"].get<double>());
}

TEST_F(CliTest, ScheduleCodegenNamesTheFileAndFieldOfABadScheduleAndWritesNothing) {
  ASSERT_EQ(quell(kThreeLink + " -o s.json").status, 0);
  nlohmann::json s;
  std::ifstream(dir_ / "s.json") >> s;
  s["points"][2].erase("K");
  std::ofstream(dir_ / "bad.json") << s.dump();
  const CliResult run = quell("codegen bad.json --schedule --ts 1e-3 --target c99 -o gen");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "quell: error: bad.json: schedule.points[2].K is missing\n") << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "gen"));
}

}  // namespace
}  // namespace quell
