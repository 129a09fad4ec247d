// CLI tests of `quell era` and `quell n4sid`. Oracle: `quell damp` of the model whose records
// (`quell impulse`, `quell sim`) the commands identify: the same modes.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_fixture.hpp"

namespace quell {
namespace {

// Two discrete modes, z ≈ r·e^{±iφ} with r ≈ 0.99, φ ≈ 0.1 and r ≈ 0.95, φ ≈ 0.5, at Ts = 0.01 s.
constexpr const char* kTwoModes = R"({
  "A": [[0.98500832, 0.09883386, 0, 0], [-0.09883386, 0.98500832, 0, 0],
        [0, 0, 0.83368734, 0.45545284], [0, 0, -0.45545284, 0.83368734]],
  "B": [[0], [1], [0], [1]], "C": [[1, 0, 0.5, 0]], "D": [[0]], "Ts": 0.01})";

TEST_F(CliTest, EraOfAnImpulseRecordHasTheModesOfTheModel) {
  file("two_modes.json", kTwoModes);
  ASSERT_EQ(quell("impulse two_modes.json --tfinal 0.99 --dt 0.01 -o h.csv").status, 0);
  const CliResult identified = quell("era h.csv --json -o identified.json");
  ASSERT_EQ(identified.status, 0) << identified.err;
  const CliResult exact = quell("damp two_modes.json --json");
  ASSERT_EQ(exact.status, 0) << exact.err;
  const auto modes = nlohmann::json::parse(identified.out);
  const auto poles = nlohmann::json::parse(exact.out)["poles"];
  EXPECT_EQ(modes["order"], 4);
  ASSERT_EQ(modes["modes"].size(), 2u);
  constexpr double kRealizationTol = 1e-8;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& pole = poles[2 * k];  // damp sorts by frequency: each conjugate pair together
    EXPECT_NEAR(modes["modes"][k]["frequency_hz"].get<double>(),
                pole["frequency"].get<double>() / (2 * std::numbers::pi), kRealizationTol);
    EXPECT_NEAR(modes["modes"][k]["damping"].get<double>(), pole["damping"].get<double>(),
                kRealizationTol);
  }
  EXPECT_TRUE(fs::exists(dir_ / "identified.json"));
}

// Oracle: `quell damp` of the model that `quell sim` drove with seeded white noise (`quell
// excite`): n4sid and moesp find its order and its modes from the two records.
TEST_F(CliTest, N4sidOfSimulatedRecordsHasTheModesOfTheModel) {
  file("two_modes.json", kTwoModes);
  ASSERT_EQ(quell("excite white --fs 100 --duration 10 -o u.csv").status, 0);
  ASSERT_EQ(quell("sim two_modes.json --input u.csv -o y.csv").status, 0);
  const auto poles = nlohmann::json::parse(quell("damp two_modes.json --json").out)["poles"];
  for (const char* method : {"n4sid", "moesp"}) {
    SCOPED_TRACE(method);
    const CliResult run = quell(std::string("n4sid u.csv y.csv --json --method ") + method);
    ASSERT_EQ(run.status, 0) << run.err;
    const auto found = nlohmann::json::parse(run.out);
    EXPECT_EQ(found["order"], 4);
    ASSERT_EQ(found["modes"].size(), 2u);
    constexpr double kNoiseFreeTol = 1e-8;
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_NEAR(found["modes"][k]["frequency_hz"].get<double>(),
                  poles[2 * k]["frequency"].get<double>() / (2 * std::numbers::pi), kNoiseFreeTol);
      EXPECT_NEAR(found["modes"][k]["damping"].get<double>(), poles[2 * k]["damping"].get<double>(),
                  kNoiseFreeTol);
    }
  }
}

TEST_F(CliTest, EraRefusesColumnsThatDoNotSplitIntoTheInputs) {
  file("h.csv", "t,y1\n0,0\n0.1,1\n0.2,0.5\n0.3,0.2\n");
  const CliResult run = quell("era h.csv --inputs 2");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("h.csv: 1 response columns do not split into --inputs 2"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace quell
